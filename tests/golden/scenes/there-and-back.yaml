# Golden-test variant of scenes/there-and-back.yaml (tests/golden/): 320x180 at 10 fps.
# Keep it in step with scenes/there-and-back.yaml; then SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden.
# Issue 13: the scholar walks right along the ground, stops, turns and walks back to the left.
# Nothing in the key frames says which way he faces: `facing: auto` (the default) faces the way
# he travels, so he turns where the walk back starts, standing still (the puppeteer flips the
# puppet about the vertical through its pelvis).
# Units: metres, degrees, seconds. See docs/scene-format.md.
screen:
  size: [3.2, 1.8]
  resolution: [320, 180]
  fps: 10
lantern:
  position: [1.6, 1.15]
  distance: 1.0
  size: 0.12
  colour: [1.0, 0.78, 0.46]
  flicker: 0.05
layers:
  - {name: hills, depth: 0.45}
  - {name: stage, depth: 0.0}
  - {name: decor, depth: 0.0}   # the carved look of the stage's obstacles: on the screen, no obstacle
objects:
  # Carved scenery drawn by tools/make_puppet_images.cpp (`build/make_puppet_images --scenery
  # scenes/scenery`). A stage obstacle keeps its polygon as its collision outline, drawn with
  # opacity 0; its look is the carved image of the same silhouette on the decor layer.
  - {name: far_hills, layer: hills, image: ../../../scenes/scenery/far_hills.png, pixels_per_metre: 200, position: [-0.004, 0.196]}
  - name: ground
    layer: stage
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.2], [0.0, 0.2]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
  - {name: ground_look, layer: decor, image: ../../../scenes/scenery/ground.png, pixels_per_metre: 500, position: [-0.004, -0.004]}
actors:
  - name: scholar
    puppet: ../../../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 10
    keyframes:
      - {t: 0, x: 0.5, y: 0.56}
      - {t: 4, x: 2.3, y: 0.56}
      - {t: 5, x: 2.3, y: 0.56}
      - {t: 9, x: 0.7, y: 0.56}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
planner:
  seed: 5
  step: 0.05
  iterations: 40000
  restarts: 4
