# A small test scene (tests/legs/puppet_extras_test.cpp): the general walks 1 m to the right, stops
# and turns back, so that the dangling part swings and the prop is carried. Units: metres, degrees, seconds.
screen:
  size: [3.2, 1.8]
  resolution: [320, 180]
  fps: 10
lantern:
  position: [1.6, 1.1]
  distance: 1.0
  size: 0.12
  colour: [1.0, 0.8, 0.5]
  flicker: 0.0
layers:
  - {name: stage, depth: 0.0}
objects:
  - name: ground
    layer: stage
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.2], [0.0, 0.2]]
    colour: [0.35, 0.22, 0.1]
actors:
  - name: general
    puppet: ../../../puppets/general/puppet.yaml
    layer: stage
    keyframes:
      - {t: 0, x: 1.0, y: 0.56}
      - {t: 2.5, x: 2.0, y: 0.56}
      - {t: 3.0, x: 2.0, y: 0.56}
      - {t: 4.5, x: 1.5, y: 0.56}
pattern:
  stride: 0.6
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-25, 25], [0, 20]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-25, 25], [0, 20]], start: back}
planner:
  seed: 3
  step: 0.05
  iterations: 8000
  restarts: 2
