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
objects:
  - name: far_hills
    layer: hills
    polygon: [[0.0, 0.2], [0.5, 0.75], [0.9, 0.55], [1.5, 0.95], [2.1, 0.6], [2.6, 0.85], [3.2, 0.5], [3.2, 0.2]]
    colour: [0.45, 0.35, 0.25]
    opacity: 0.6
  - name: willow
    layer: trees
    polygon: [[2.55, 0.25], [2.62, 0.25], [2.63, 0.9], [2.85, 1.1], [2.7, 1.25], [2.5, 1.2], [2.38, 1.05], [2.56, 0.9]]
    colour: [0.2, 0.35, 0.15]
    opacity: 0.85
  - name: reeds
    layer: trees
    polygons:
      - [[1.15, 0.1], [1.17, 0.1], [1.2, 0.42], [1.18, 0.42]]
      - [[1.95, 0.1], [1.97, 0.1], [1.94, 0.4], [1.92, 0.4]]
    colour: [0.3, 0.4, 0.15]
  - name: ground_left
    layer: stage
    polygon: [[0.0, 0.0], [1.0, 0.0], [1.0, 0.25], [0.0, 0.25]]
    colour: [0.35, 0.22, 0.1]
  - name: ground_right
    layer: stage
    polygon: [[2.2, 0.0], [3.2, 0.0], [3.2, 0.25], [2.2, 0.25]]
    colour: [0.35, 0.22, 0.1]
  - name: bridge
    layer: stage
    # A humped deck over an arch: concave underneath.
    polygon: [[0.85, 0.25], [1.1, 0.34], [1.35, 0.41], [1.6, 0.44], [1.85, 0.41], [2.1, 0.34], [2.35, 0.25],
              [2.35, 0.2], [2.1, 0.28], [1.95, 0.3], [1.85, 0.22], [1.6, 0.12], [1.35, 0.22],
              [1.25, 0.3], [1.1, 0.28], [0.85, 0.2]]
    texture: ../../../scenes/textures/wood.png
    colour: [0.4, 0.25, 0.12]
    draw_order: 1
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
