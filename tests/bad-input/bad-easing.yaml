# expect-exit: 1
# expect: tests/bad-input/bad-easing.yaml:50:18: error: timing.easing must be one of walk, ease, linear; got 'eaze'; did you mean 'ease'?
# Figure 9(c) of the paper: uneven ground, rocks and a step. The legs swing as pendulums
# and must comply: knees bend on the step and over the rocks, feet never sink in.
# Units: metres, degrees, seconds. See docs/scene-format.md.
screen:
  size: [3.2, 1.8]
  resolution: [1280, 720]
  fps: 25
lantern:
  position: [1.7, 1.1]
  distance: 1.0
  size: 0.12
  colour: [1.0, 0.8, 0.5]
  flicker: 0.05
layers:
  - {name: sky, depth: 0.5}
  - {name: stage, depth: 0.0}
objects:
  - name: moon
    layer: sky
    polygon: [[2.6, 1.45], [2.68, 1.52], [2.7, 1.6], [2.66, 1.68], [2.58, 1.72], [2.63, 1.62], [2.63, 1.52]]
    colour: [0.85, 0.8, 0.55]
    opacity: 0.5
  - name: ground
    layer: stage
    # Uneven ground rising to a step at x = 2.0.
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.38], [2.0, 0.38], [2.0, 0.27], [1.7, 0.26], [1.4, 0.23],
              [1.1, 0.24], [0.8, 0.21], [0.5, 0.22], [0.2, 0.2], [0.0, 0.21]]
    colour: [0.35, 0.22, 0.1]
  - name: rocks
    layer: stage
    polygons:
      - [[0.95, 0.23], [1.0, 0.28], [1.07, 0.3], [1.13, 0.27], [1.16, 0.235]]
      - [[1.55, 0.24], [1.6, 0.3], [1.68, 0.31], [1.72, 0.26]]
    colour: [0.3, 0.28, 0.25]
    draw_order: 1
actors:
  - name: scholar
    puppet: ../../puppets/scholar/puppet.yaml
    layer: stage
    keyframes:
      - {t: 0, x: 0.4, y: 0.56}
      - {t: 9, x: 2.7, y: 0.72}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
timing: {easing: eaze}
planner:
  seed: 3
  step: 0.05
  iterations: 40000
  restarts: 4
