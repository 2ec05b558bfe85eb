# nasgrasp object catalogue. Units: metres, kilograms, pascals, seconds.
# Every field is documented in docs/objects.md. Meshes are made by the project
# (`nasgrasp objects make-meshes`), one convex part per OBJ object group.
# `grasp` is a hand-picked good top-down grasp in the object frame O (Z up, the object standing
# on the table): TCP at (x, y, z) of O, closing direction at yaw from X of O.

objects:
  # ---- 10 rigid targets (paper: 10 target objects x 10 poses) ----
  - {name: carton,    category: target, mesh: meshes/carton.obj,    mass_kg: 0.15, friction: 0.7, color: [0.85, 0.75, 0.45], material: {pattern: label, second: [0.25, 0.30, 0.55], scale_m: 0.03, specular: 0.05}, grasp: {z: 0.07,  yaw: 0.0}}
  - {name: can,       category: target, mesh: meshes/can.obj,       mass_kg: 0.35, friction: 0.6, rolling_friction: 0.0015, color: [0.80, 0.15, 0.15], material: {pattern: label, second: [0.95, 0.95, 0.95], scale_m: 0.035, specular: 0.6, shininess: 64}, grasp: {z: 0.09,  yaw: 0.0}}
  - {name: bottle,    category: target, mesh: meshes/bottle.obj,    mass_kg: 0.15, friction: 0.6, color: [0.20, 0.60, 0.35], material: {pattern: label, second: [0.95, 0.90, 0.80], scale_m: 0.04, specular: 0.5, shininess: 96}, grasp: {z: 0.200, yaw: 0.0}}
  - {name: mug,       category: target, mesh: meshes/mug.obj,       mass_kg: 0.30, friction: 0.7, color: [0.95, 0.95, 0.92], material: {pattern: stripes, second: [0.20, 0.35, 0.70], scale_m: 0.015, specular: 0.4, shininess: 64}, grasp: {z: 0.065, yaw: 1.5708}}
  - {name: banana,    category: target, mesh: meshes/banana.obj,    mass_kg: 0.12, friction: 0.8, color: [0.95, 0.85, 0.20], material: {pattern: noise, second: [0.55, 0.40, 0.10], scale_m: 0.01, specular: 0.1}, grasp: {x: 0.0, y: -0.03, z: 0.02, yaw: 1.5708}}
  - {name: hammer,    category: target, mesh: meshes/hammer.obj,    mass_kg: 0.30, friction: 0.8, color: [0.55, 0.35, 0.20], material: {pattern: wood, second: [0.35, 0.20, 0.10], scale_m: 0.006, specular: 0.1}, grasp: {x: 0.03, z: 0.02, yaw: 1.5708}}
  - {name: ball,      category: target, mesh: meshes/ball.obj,      mass_kg: 0.06, friction: 0.8, color: [0.20, 0.45, 0.90], material: {pattern: stripes, second: [0.95, 0.95, 0.95], scale_m: 0.02, specular: 0.3}, grasp: {z: 0.0325, yaw: 0.0}}
  - {name: remote,    category: target, mesh: meshes/remote.obj,    mass_kg: 0.12, friction: 0.7, color: [0.15, 0.15, 0.18], material: {pattern: checks, second: [0.30, 0.30, 0.35], scale_m: 0.008, specular: 0.35, shininess: 48}, grasp: {z: 0.018, yaw: 1.5708}}
  - {name: toy_block, category: target, mesh: meshes/toy_block.obj, mass_kg: 0.04, friction: 0.7, color: [0.90, 0.30, 0.60], material: {pattern: noise, second: [0.70, 0.15, 0.40], scale_m: 0.015, specular: 0.2}, grasp: {z: 0.03,  yaw: 0.0}}
  - {name: cup,       category: target, mesh: meshes/cup.obj,       mass_kg: 0.08, friction: 0.7, color: [0.30, 0.75, 0.80], material: {pattern: paper, second: [0.15, 0.55, 0.60], scale_m: 0.02}, grasp: {z: 0.06,  yaw: 0.0}}

  # ---- 3 adversarial distractors (thin edges, strong curvature, concavities) ----
  - {name: thin_plate, category: distractor, mesh: meshes/thin_plate.obj, mass_kg: 0.08, friction: 0.7, color: [0.70, 0.70, 0.75], material: {pattern: noise, second: [0.55, 0.55, 0.60], scale_m: 0.01, specular: 0.7, shininess: 128}, grasp: {z: 0.017, yaw: 1.5708}}
  - {name: ring,       category: distractor, mesh: meshes/ring.obj,       mass_kg: 0.05, friction: 0.7, color: [0.95, 0.55, 0.10], material: {pattern: plain, specular: 0.3}, grasp: {z: 0.017, yaw: 0.0}}
  - {name: star,       category: distractor, mesh: meshes/star.obj,       mass_kg: 0.06, friction: 0.7, color: [0.55, 0.25, 0.75], material: {pattern: checks, second: [0.85, 0.75, 0.30], scale_m: 0.012, specular: 0.2}, grasp: {x: 0.032, z: 0.022, yaw: 1.5708}}

  # ---- unseen categories (paper table 8): transparent ----
  - {name: glass, category: unseen, mesh: meshes/glass.obj, mass_kg: 0.20, friction: 0.5, transparent: true, color: [0.80, 0.90, 0.95], grasp: {z: 0.075, yaw: 0.0}}

  # ---- 5 low-stiffness deformables (paper section 4.4.2), Bullet deformable bodies ----
  # soft.model: volume = Neo-Hookean tetrahedral grid (youngs_modulus_pa, poisson_ratio,
  # damping [s]); cloth / shell = mass-spring surface (spring_stiffness, bending_stiffness [N/m]).
  # soft.damage: the grasp fails as `damaged` past any of the given limits.
  - name: sponge
    category: deformable
    mass_kg: 0.012
    friction: 1.0
    color: [0.95, 0.85, 0.30]
    grasp: {z: 0.025, yaw: 0.0}
    soft: {model: volume, shape: box, size: [0.05, 0.08, 0.04], cells: [3, 5, 2], youngs_modulus_pa: 3.0e+4, poisson_ratio: 0.3, damping: 0.01, substeps: 16, damage: {max_strain: 0.45}}
  - name: bubble_wrap
    category: deformable
    mass_kg: 0.008
    friction: 0.6
    color: [0.85, 0.92, 0.95]
    grasp: {z: 0.02, yaw: 0.0}
    soft: {model: volume, shape: box, size: [0.06, 0.08, 0.03], cells: [3, 4, 2], youngs_modulus_pa: 6.0e+4, poisson_ratio: 0.2, damping: 0.01, substeps: 16, damage: {max_grip_force_n: 12.0}}
  - name: tissue
    category: deformable
    mass_kg: 0.004
    friction: 0.9
    color: [0.97, 0.97, 0.97]
    grasp: {z: 0.025, yaw: 0.0}
    soft: {model: volume, shape: box, size: [0.05, 0.06, 0.03], cells: [3, 3, 2], youngs_modulus_pa: 1.5e+4, poisson_ratio: 0.2, damping: 0.01, substeps: 16, damage: {max_grip_force_n: 8.0}}
  - name: plastic_box
    category: deformable
    mass_kg: 0.03
    friction: 0.6
    color: [0.60, 0.80, 0.95]
    grasp: {z: 0.03, yaw: 0.0}
    soft: {model: shell, shape: box, size: [0.06, 0.09, 0.05], cells: [3, 4, 2], spring_stiffness: 1500.0, bending_stiffness: 300.0, substeps: 16, damage: {max_compression: 0.3}}
  - name: paper_core
    category: deformable
    mass_kg: 0.05
    friction: 0.7
    color: [0.70, 0.55, 0.40]
    grasp: {z: 0.075, yaw: 0.0}
    soft: {model: shell, shape: tube, size: [0.045, 0.0, 0.10], cells: [12, 1, 4], spring_stiffness: 30000.0, bending_stiffness: 10000.0, substeps: 48, damage: {max_compression: 0.30}}

  # ---- unseen flexible: a cable lying on the table ----
  - name: cable
    category: unseen
    mass_kg: 0.02
    friction: 0.8
    color: [0.10, 0.10, 0.10]
    grasp: {z: 0.016, yaw: 1.5708}
    soft: {model: volume, shape: box, size: [0.24, 0.018, 0.018], cells: [12, 1, 1], youngs_modulus_pa: 2.0e+5, poisson_ratio: 0.3, damping: 0.01, substeps: 16, damage: {max_strain: 0.8}}
