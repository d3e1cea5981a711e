# Issue 13: the scholar climbs four steps, crosses a landing and goes down four steps. The
# risers are 5 cm (about a third of a shin), the treads 20 cm: each foot plants on a tread and
# the pelvis follows the stair's height, so the supporting foot always rests on it.
# Units: metres, degrees, seconds. See docs/scene-format.md.
screen:
  size: [3.2, 1.8]
  resolution: [1280, 720]
  fps: 25
lantern:
  position: [1.6, 1.15]
  distance: 1.0
  size: 0.12
  colour: [1.0, 0.78, 0.46]
  flicker: 0.05
layers:
  - {name: hills, depth: 0.45}
  - {name: stage, depth: 0.0}
objects:
  - name: far_hills
    layer: hills
    polygon: [[0.0, 0.2], [0.6, 0.7], [1.2, 0.5], [1.9, 0.9], [2.5, 0.6], [3.2, 0.8], [3.2, 0.2]]
    colour: [0.45, 0.35, 0.25]
    opacity: 0.6
  - name: stairs
    layer: stage
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.2], [2.5, 0.2], [2.5, 0.25], [2.3, 0.25], [2.3, 0.3],
              [2.1, 0.3], [2.1, 0.35], [1.9, 0.35], [1.9, 0.4], [1.4, 0.4], [1.4, 0.35], [1.2, 0.35],
              [1.2, 0.3], [1.0, 0.3], [1.0, 0.25], [0.8, 0.25], [0.8, 0.2], [0.0, 0.2]]
    colour: [0.4, 0.28, 0.15]
actors:
  - name: scholar
    puppet: ../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 10
    keyframes:
      - {t: 0, x: 0.35, y: 0.56}
      - {t: 10, x: 2.85, y: 0.56}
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
