# Clutter removal, packed (VGN / GIGA's benchmark adapted to the UR5; docs/clutter.md): 5 objects
# of the catalogue's rigid targets and distractors, drawn with replacement and scaled by 0.9-1.1,
# stood upright at random yaw where each touches nothing in a 0.30 m workspace; then see,
# detect, grasp, judge, until the workspace is empty, the detector finds no grasp or 2 attempts
# in a row fail. Every detector clears the same 100 initial scenes. The networks see a 288 px
# crop centred on the workspace (it spans 264 px from 0.70 m), resized to their input; the
# released GG-CNN's preset crops 300 px. All detectors share the trial block's planning (the
# finger check over the 20 best grasps, centring on the closing line).
# Run: nasgrasp run experiments/clutter_packed.yaml --jobs 2
name: clutter_packed
seed: 47
crop_size: 288
detectors:
  - {name: model_ii,       model: ../results/models/model_ii.pt}
  - {name: ggcnn,          model: ../results/models/ggcnn.pt}
  - {name: grconvnet,      model: ../results/models/grconvnet.pt}
  - {name: ggcnn_released, torchscript: ../results/models/ggcnn_cornell_released/ggcnn_cornell.pt, preset: ggcnn}
  - {name: antipodal,      baseline: antipodal}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
trial: {force_limit_n: 40, lift_height_m: 0.20, hold_time_s: 1.0, finger_check_top_k: 20}
clutter: {scenario: packed, objects: 5, workspace_m: 0.30, scale: [0.9, 1.1], rounds: 100}
outputs: {strips: failures, max_strips: 60}
