# The detector library: LibTorch only (never Bullet or EGL).
add_library(nasgrasp_model
  ablation_table.cc
  antipodal_detector.cc
  architecture_search.cc
  search_effectiveness.cc
  attention.cc
  cam.cc
  cells.cc
  dataset_split.cc
  detect_in_crop.cc
  evaluation.cc
  exported_network.cc
  flops.cc
  grasp_dataset.cc
  grasp_drawing.cc
  grasp_network.cc
  grasp_postprocess.cc
  grasp_rectangle.cc
  line_plot.cc
  memory_release.cc
  model_file.cc
  preprocess.cc
  proxy_study.cc
  proxy_validation.cc
  rsc_block.cc
  support_surface.cc
  trainer.cc
  training_example.cc
  zero_cost.cc
)
target_include_directories(nasgrasp_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nasgrasp_model PUBLIC nasgrasp_common ${TORCH_LIBRARIES} ${OpenCV_LIBS} PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(nasgrasp_model SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(nasgrasp_model PRIVATE -Wall -Wextra -Wno-unused-parameter)
