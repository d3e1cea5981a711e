# Golden-test variant of scenes/terrain.yaml (tests/golden/): 320x180 at 10 fps, paths fixed up.
# Keep it in step with scenes/terrain.yaml; then SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden.
# Figure 9(c) of the paper: uneven ground, rocks and a step. The legs swing as pendulums
# and must comply: knees bend on the step and over the rocks, feet never sink in.
# Units: metres, degrees, seconds. See docs/scene-format.md.
screen:
  size: [3.2, 1.8]
  resolution: [320, 180]
  fps: 10
lantern:
  position: [1.7, 1.1]
  distance: 1.0
  size: 0.12
  colour: [1.0, 0.8, 0.5]
  flicker: 0.05
layers:
  - {name: sky, depth: 0.5}
  - {name: stage, depth: 0.0}
  - {name: decor, depth: 0.0}   # the carved look of the stage's obstacles: on the screen, no obstacle
objects:
  # Carved scenery (tools/make_puppet_images.cpp; docs/scene-format.md, carved scenery).
  - {name: moon, layer: sky, image: ../../../scenes/scenery/moon.png, pixels_per_metre: 200, position: [2.536, 1.476]}
  - name: ground
    layer: stage
    # Uneven ground rising to a step at x = 2.0.
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.38], [2.0, 0.38], [2.0, 0.27], [1.7, 0.26], [1.4, 0.23],
              [1.1, 0.24], [0.8, 0.21], [0.5, 0.22], [0.2, 0.2], [0.0, 0.21]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
  - name: rocks
    layer: stage
    polygons:
      - [[0.95, 0.23], [1.0, 0.28], [1.07, 0.3], [1.13, 0.27], [1.16, 0.235]]
      - [[1.55, 0.24], [1.6, 0.3], [1.68, 0.31], [1.72, 0.26]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
    draw_order: 1
  - {name: ground_look, layer: decor, image: ../../../scenes/scenery/terrain_ground.png, pixels_per_metre: 500, position: [-0.004, -0.004]}
  - {name: rocks_look, layer: decor, image: ../../../scenes/scenery/rocks.png, pixels_per_metre: 500, position: [0.946, 0.226]}
actors:
  - name: scholar
    puppet: ../../../puppets/scholar/puppet.yaml
    layer: stage
    keyframes:  # as scenes/terrain.yaml
      - {t: 0, x: 0.4, y: 0.53, j7: 40, j8: -80, j9: 40, j10: -80}
      - {t: 9, x: 2.7, y: 0.7, j7: 40, j8: -80, j9: 40, j10: -80}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
planner:
  seed: 3
  step: 0.05
  iterations: 40000
  restarts: 4
