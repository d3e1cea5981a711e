# The scholar: a Chinese shadow-play puppet in profile, facing +x (to the right).
# Proportions follow real hide puppets: a large head with a scholar's winged hat
# (about a quarter of the height), long arms in wide sleeves that reach the knees,
# and a cloth robe whose skirt hangs over the thighs. Height, hat to sole: 0.85 m.
# Units: metres and degrees. Each part's outline is in its joint's frame, pivot at (0, 0).
# Meshes and textures are made by tools/make_puppet_assets from these outlines.
name: scholar
joints:
  - id: 1
    name: pelvis
    parent: none
    limits: [-25, 25]          # the pelvis's theta
    part:
      name: skirt
      outline: [[-0.055, 0.09], [0.06, 0.09], [0.075, 0.0], [0.10, -0.17], [0.085, -0.20],
                [0.03, -0.185], [-0.02, -0.20], [-0.085, -0.19], [-0.09, -0.16], [-0.065, 0.0]]
      mesh: meshes/nothing.obj
      texture: ../../../assets/explicit-scholar/textures/skirt.png
      draw_order: 4
  - id: 2
    name: torso
    parent: 1
    pivot: [0.0, 0.08]
    limits: [-20, 30]
    part:
      name: torso_head
      outline: [[-0.06, 0.0], [0.06, 0.0], [0.075, 0.12], [0.07, 0.19], [0.025, 0.225],
                [0.05, 0.245], [0.075, 0.265], [0.09, 0.30], [0.075, 0.33], [0.07, 0.35],
                [0.075, 0.36], [0.06, 0.45], [-0.04, 0.45], [-0.11, 0.40], [-0.11, 0.38],
                [-0.05, 0.36], [-0.06, 0.30], [-0.03, 0.24], [-0.065, 0.19], [-0.07, 0.10]]
      mesh: ../../../assets/explicit-scholar/meshes/torso_head.obj
      texture: ../../../assets/explicit-scholar/textures/torso_head.png
      draw_order: 5
  - id: 3
    name: near_upper_arm
    parent: 2
    pivot: [0.005, 0.19]
    limits: [-70, 70]
    part:
      outline: [[-0.025, 0.02], [0.025, 0.02], [0.022, -0.17], [-0.022, -0.17]]
      mesh: ../../../assets/explicit-scholar/meshes/upper_arm.obj
      texture: ../../../assets/explicit-scholar/textures/near_sleeve.png
      draw_order: 6
  - id: 4
    name: near_forearm
    parent: 3
    pivot: [0.0, -0.17]
    limits: [-10, 100]
    part:
      outline: [[-0.022, 0.01], [0.022, 0.01], [0.028, -0.16], [0.035, -0.19], [0.015, -0.21],
                [0.0, -0.23], [-0.015, -0.21], [-0.03, -0.17]]
      mesh: ../../../assets/explicit-scholar/meshes/forearm.obj
      texture: ../../../assets/explicit-scholar/textures/near_cuff.png
      draw_order: 6
  - id: 5
    name: far_upper_arm
    parent: 2
    pivot: [-0.005, 0.19]
    limits: [-70, 70]
    part:
      outline: [[-0.025, 0.02], [0.025, 0.02], [0.022, -0.17], [-0.022, -0.17]]
      mesh: ../../../assets/explicit-scholar/meshes/upper_arm.obj
      texture: ../../../assets/explicit-scholar/textures/far_sleeve.png
      draw_order: 2
  - id: 6
    name: far_forearm
    parent: 5
    pivot: [0.0, -0.17]
    limits: [-10, 100]
    part:
      outline: [[-0.022, 0.01], [0.022, 0.01], [0.028, -0.16], [0.035, -0.19], [0.015, -0.21],
                [0.0, -0.23], [-0.015, -0.21], [-0.03, -0.17]]
      mesh: ../../../assets/explicit-scholar/meshes/forearm.obj
      texture: ../../../assets/explicit-scholar/textures/far_cuff.png
      draw_order: 2
  - id: 7
    name: near_thigh
    parent: 1
    pivot: [0.01, 0.0]
    limits: [-60, 70]
    pendulum: {length: 0.075, damping: 2.0}
    part:
      outline: [[-0.025, 0.01], [0.025, 0.01], [0.02, -0.15], [-0.02, -0.15]]
      mesh: ../../../assets/explicit-scholar/meshes/thigh.obj
      texture: ../../../assets/explicit-scholar/textures/near_trouser.png
      draw_order: 3
  - id: 8
    name: near_shin
    parent: 7
    pivot: [0.0, -0.15]
    limits: [-110, 5]
    pendulum: {length: 0.09, damping: 2.0}
    part:
      outline: [[-0.018, 0.01], [0.018, 0.01], [0.016, -0.15], [0.07, -0.155], [0.075, -0.17],
                [-0.02, -0.17], [-0.02, -0.15]]
      mesh: ../../../assets/explicit-scholar/meshes/shin.obj
      texture: ../../../assets/explicit-scholar/textures/near_boot.png
      draw_order: 3
  - id: 9
    name: far_thigh
    parent: 1
    pivot: [-0.01, 0.0]
    limits: [-60, 70]
    pendulum: {length: 0.075, damping: 2.0}
    part:
      outline: [[-0.025, 0.01], [0.025, 0.01], [0.02, -0.15], [-0.02, -0.15]]
      mesh: ../../../assets/explicit-scholar/meshes/thigh.obj
      texture: ../../../assets/explicit-scholar/textures/far_trouser.png
      draw_order: 1
  - id: 10
    name: far_shin
    parent: 9
    pivot: [0.0, -0.15]
    limits: [-110, 5]
    pendulum: {length: 0.09, damping: 2.0}
    part:
      outline: [[-0.018, 0.01], [0.018, 0.01], [0.016, -0.15], [0.07, -0.155], [0.075, -0.17],
                [-0.02, -0.17], [-0.02, -0.15]]
      mesh: ../../../assets/explicit-scholar/meshes/shin.obj
      texture: ../../../assets/explicit-scholar/textures/far_boot.png
      draw_order: 1
# Where the puppeteer's rods hold the puppet: the neck and both hands.
rods:
  - {joint: 2, at: [0.0, 0.22]}
  - {joint: 4, at: [0.0, -0.2]}
  - {joint: 6, at: [0.0, -0.2]}
