# Golden-test variant of scenes/meeting.yaml (tests/golden/): 320x180 at 10 fps, paths fixed up.
# Keep it in step with scenes/meeting.yaml; then SHADOWPLAY_UPDATE_GOLDENS=1 ctest -R golden.
# Two actors meet on the bridge; the scholar avoids the lady (see scenes/meeting.yaml).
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
  - {name: trees, depth: 0.2}
  - {name: stage, depth: 0.0}
  - {name: rail, depth: 0.0}    # the bridge's railing: on the screen, but no obstacle
  - {name: decor, depth: 0.0}   # the carved look of the stage's obstacles: on the screen, no obstacle
objects:
  - {name: far_hills, layer: hills, image: ../../../scenes/scenery/bridge_hills.png, pixels_per_metre: 200, position: [-0.004, 0.196]}
  # Carved scenery drawn by tools/make_puppet_images.cpp (`build/make_puppet_images --scenery
  # scenes/scenery`): a willow with carved leaves and a pavilion with lattice windows.
  - {name: willow, layer: trees, image: ../../../scenes/scenery/willow.png, pixels_per_metre: 300, position: [2.296, 0.246], opacity: 0.9}
  - {name: pavilion, layer: trees, image: ../../../scenes/scenery/pavilion.png, pixels_per_metre: 300, position: [0.376, 0.246], opacity: 0.9}
  - {name: reeds, layer: trees, image: ../../../scenes/scenery/reeds.png, pixels_per_metre: 300, position: [1.046, 0.096]}
  - name: ground_left
    layer: stage
    polygon: [[0.0, 0.0], [1.0, 0.0], [1.0, 0.25], [0.0, 0.25]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
  - name: ground_right
    layer: stage
    polygon: [[2.2, 0.0], [3.2, 0.0], [3.2, 0.25], [2.2, 0.25]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
  - name: bridge
    layer: stage
    # A humped deck over an arch: concave underneath.
    polygon: [[0.85, 0.25], [1.1, 0.34], [1.35, 0.41], [1.6, 0.44], [1.85, 0.41], [2.1, 0.34], [2.35, 0.25],
              [2.35, 0.2], [2.1, 0.28], [1.95, 0.3], [1.85, 0.22], [1.6, 0.12], [1.35, 0.22],
              [1.25, 0.3], [1.1, 0.28], [0.85, 0.2]]
    texture: ../../../scenes/textures/wood.png
    colour: [0.4, 0.25, 0.12]
    draw_order: 1
  - {name: railing, layer: rail, image: ../../../scenes/scenery/railing.png, pixels_per_metre: 500, position: [0.856, 0.246]}
  # The two banks' carved look (their polygons above are their collision outlines).
  - {name: ground_look, layer: decor, image: ../../../scenes/scenery/bridge_ground.png, pixels_per_metre: 500, position: [-0.004, -0.004]}
actors:
  - name: lady
    puppet: ../../../puppets/lady/puppet.yaml
    layer: stage
    draw_order: 9
    pattern:   # small steps, arms held close: her own pace and swing
      stride: 0.5
      groups:
        - {name: near_arm, joints: [3, 4], limits: [[-12, 12], [20, 40]], start: back}
        - {name: far_arm, joints: [5, 6], limits: [[-12, 12], [20, 40]], start: forward}
    keyframes:
      - {t: 0, x: 2.9, y: 0.6}
      - {t: 4.5, x: 1.88, y: 0.8}
      - {t: 5.5, j2: -20}                      # she bows
      - {t: 6.5, j2: 0}
      - {t: 7.5, x: 1.9, facing: right}        # turns to go
      - {t: 11, x: 3.08, y: 0.6}
  - name: scholar
    puppet: ../../../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 10
    avoid: [lady]
    keyframes:
      - {t: 0, x: 0.3, y: 0.6}
      - {t: 4.5, x: 1.34, y: 0.8}
      - {t: 5.2, j2: 0}
      - {t: 6.0, j2: -20}                      # he bows in answer
      - {t: 7.0, j2: 0}
      - {t: 10.5, x: 2.5, y: 0.6}              # and follows her off (too soon: avoid makes him wait)
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
planner:
  seed: 7
  step: 0.05
  iterations: 40000
  restarts: 4
captions:
  - {t: 4.8, until: 7.0, text: "桥上相逢，相互行礼"}
  - {t: 8.0, until: 11.0, text: "小姐先行，书生随后"}
