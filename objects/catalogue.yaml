# nasgrasp object catalogue. Units: metres, kilograms, pascals, seconds.
# Every field is documented in docs/objects.md. Meshes are made by the project
# (`nasgrasp objects make-meshes`), one convex part per OBJ object group.
# `grasp` is a hand-picked good top-down grasp in the object frame O (Z up, the object standing
# on the table): TCP at (x, y, z) of O, closing direction at yaw from X of O.

objects:
  # ---- 10 rigid targets (paper: 10 target objects x 10 poses) ----
  - {name: carton,    category: target, mesh: meshes/carton.obj,    mass_kg: 0.15, friction: 0.7, color: [0.85, 0.75, 0.45], grasp: {z: 0.07,  yaw: 0.0}}
  - {name: can,       category: target, mesh: meshes/can.obj,       mass_kg: 0.35, friction: 0.6, color: [0.80, 0.15, 0.15], grasp: {z: 0.09,  yaw: 0.0}}
  - {name: bottle,    category: target, mesh: meshes/bottle.obj,    mass_kg: 0.15, friction: 0.6, color: [0.20, 0.60, 0.35], grasp: {z: 0.212, yaw: 0.0}}
  - {name: mug,       category: target, mesh: meshes/mug.obj,       mass_kg: 0.30, friction: 0.7, color: [0.95, 0.95, 0.92], grasp: {z: 0.065, yaw: 1.5708}}
  - {name: banana,    category: target, mesh: meshes/banana.obj,    mass_kg: 0.12, friction: 0.8, color: [0.95, 0.85, 0.20], grasp: {x: 0.0, y: -0.03, z: 0.02, yaw: 1.5708}}
  - {name: hammer,    category: target, mesh: meshes/hammer.obj,    mass_kg: 0.30, friction: 0.8, color: [0.55, 0.35, 0.20], grasp: {x: 0.03, z: 0.02, yaw: 1.5708}}
  - {name: ball,      category: target, mesh: meshes/ball.obj,      mass_kg: 0.06, friction: 0.8, color: [0.20, 0.45, 0.90], grasp: {z: 0.0325, yaw: 0.0}}
  - {name: remote,    category: target, mesh: meshes/remote.obj,    mass_kg: 0.12, friction: 0.7, color: [0.15, 0.15, 0.18], grasp: {z: 0.018, yaw: 1.5708}}
  - {name: toy_block, category: target, mesh: meshes/toy_block.obj, mass_kg: 0.04, friction: 0.7, color: [0.90, 0.30, 0.60], grasp: {z: 0.03,  yaw: 0.0}}
  - {name: cup,       category: target, mesh: meshes/cup.obj,       mass_kg: 0.08, friction: 0.7, color: [0.30, 0.75, 0.80], grasp: {z: 0.06,  yaw: 0.0}}

  # ---- 3 adversarial distractors (thin edges, strong curvature, concavities) ----
  - {name: thin_plate, category: distractor, mesh: meshes/thin_plate.obj, mass_kg: 0.08, friction: 0.7, color: [0.70, 0.70, 0.75], grasp: {z: 0.017, yaw: 1.5708}}
  - {name: ring,       category: distractor, mesh: meshes/ring.obj,       mass_kg: 0.05, friction: 0.7, color: [0.95, 0.55, 0.10], grasp: {x: 0.03, z: 0.015, yaw: 1.5708}}
  - {name: star,       category: distractor, mesh: meshes/star.obj,       mass_kg: 0.06, friction: 0.7, color: [0.55, 0.25, 0.75], grasp: {x: 0.032, z: 0.022, yaw: 1.5708}}

  # ---- unseen categories (paper table 8): transparent ----
  - {name: glass, category: unseen, mesh: meshes/glass.obj, mass_kg: 0.20, friction: 0.5, transparent: true, color: [0.80, 0.90, 0.95], grasp: {z: 0.075, yaw: 0.0}}
