# expect-exit: 1
# expect: tests/bad-input/actor-pattern-beyond-limits.yaml:25:53: error: swing limits [-80, 12] deg go beyond joint 3 'near_upper_arm' limits [-70, 70] deg
# An actor's own swing pattern goes beyond its puppet's joint limits.
screen:
  size: [3.2, 1.8]
  resolution: [320, 180]
  fps: 10
lantern:
  position: [1.6, 1.1]
  distance: 1.0
  size: 0.12
layers:
  - {name: stage, depth: 0.0}
objects:
  - name: ground
    layer: stage
    polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.25], [0.0, 0.25]]
actors:
  - name: lady
    puppet: ../../puppets/lady/puppet.yaml
    layer: stage
    pattern:
      stride: 0.5
      groups:
        - {name: near_arm, joints: [3, 4], limits: [[-80, 12], [20, 40]]}
    keyframes:
      - {t: 0, x: 2.6, y: 0.52}
      - {t: 3, x: 2.0, y: 0.52}
  - name: scholar
    puppet: ../../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 1
    keyframes:
      - {t: 0, x: 0.5, y: 0.56}
      - {t: 3, x: 1.2, y: 0.56}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
planner:
  seed: 5
  iterations: 20000
