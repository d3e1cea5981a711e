# Issue 13: the scholar stands in a pocket of rock whose way out, under a low lintel, is lower
# than his hat: he must duck (bend at the hips and waist) to get out, straightening again once
# he is clear. The planner finds the duck; every later stage keeps it (no stage after primary
# fails on a path the planner found valid).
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
  - {name: far_hills, layer: hills, image: scenery/far_hills.png, pixels_per_metre: 200, position: [-0.004, 0.196]}
  - name: ground
    layer: stage
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.2], [0.0, 0.2]]
    colour: [0.3, 0.2, 0.12]
  - name: rock
    layer: stage
    # The pocket: a back wall, a ceiling at 1.25 m and, on the way out, a lintel whose
    # underside (0.97 m) is below the standing scholar's hat (about 1.05 m).
    polygon: [[0.0, 0.2], [0.2, 0.2], [0.2, 1.25], [1.2, 1.25], [1.2, 0.97], [1.5, 0.97],
              [1.62, 1.12], [1.7, 1.5], [1.2, 1.62], [0.5, 1.58], [0.0, 1.5]]
    colour: [0.36, 0.24, 0.14]
actors:
  - name: scholar
    puppet: ../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 10
    keyframes:
      - {t: 0, x: 0.6, y: 0.56}
      - {t: 4, x: 2.0, y: 0.56}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
planner:
  seed: 4
  step: 0.05
  iterations: 60000
  restarts: 4
