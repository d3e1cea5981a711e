# Golden-test variant of scenes/boiler.yaml (tests/golden/): 320x180 at 10 fps, paths fixed up.
# Keep it in step with scenes/boiler.yaml; then SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden.
# Figure 9(b) of the paper: the scholar starts inside a boiler and climbs out.
# Inside, the walls leave the arms little room, so the swing must give way; outside it
# resumes. The boiler is one concave (U-shaped) outline on the scholar's layer.
# Units: metres, degrees, seconds. See docs/scene-format.md.
screen:
  size: [3.2, 1.8]
  resolution: [320, 180]
  fps: 10
lantern:
  position: [1.5, 1.2]
  distance: 1.0
  size: 0.12
  colour: [1.0, 0.74, 0.42]
  flicker: 0.07
layers:
  - {name: kitchen, depth: 0.3}
  - {name: stage, depth: 0.0}
  - {name: decor, depth: 0.0}   # the carved look of the stage's obstacles: on the screen, no obstacle
objects:
  # Carved scenery drawn by tools/make_puppet_images.cpp (`build/make_puppet_images --scenery
  # scenes/scenery`). A stage obstacle keeps its polygon as its collision outline, drawn with
  # opacity 0; its look is the carved image of the same silhouette on the decor layer.
  - {name: stove_wall, layer: kitchen, image: ../../../scenes/scenery/stove_wall.png, pixels_per_metre: 300, position: [0.596, 0.196]}
  - {name: fire, layer: kitchen, image: ../../../scenes/scenery/fire.png, pixels_per_metre: 300, position: [0.996, 0.196]}
  - name: ground
    layer: stage
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.22], [0.0, 0.22]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
  - name: boiler
    layer: stage
    polygon: [[1.02, 0.22], [1.48, 0.22], [1.48, 0.72], [1.51, 0.76], [1.41, 0.76], [1.41, 0.3],
              [1.09, 0.3], [1.09, 0.76], [0.99, 0.76], [1.02, 0.72]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
    draw_order: 2
  - {name: ground_look, layer: decor, image: ../../../scenes/scenery/boiler_ground.png, pixels_per_metre: 500, position: [-0.004, -0.004]}
  - {name: boiler_look, layer: decor, image: ../../../scenes/scenery/boiler.png, pixels_per_metre: 500, position: [0.986, 0.216]}
actors:
  - name: scholar
    puppet: ../../../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 1
    keyframes:
      - {t: 0, x: 1.25, y: 0.635}
      - {t: 8, x: 2.45, y: 0.57}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
planner:
  seed: 11
  step: 0.05
  iterations: 60000
  restarts: 6
