# expect-exit: 1
# expect: tests/bad-input/avoid-unknown-actor.yaml:29:13: error: actor 'scholar' avoids 'ladyy', which is not an actor of the scene; did you mean 'lady'?
# An actor avoids a name that is no actor of the scene (a typo).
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
    keyframes:
      - {t: 0, x: 2.6, y: 0.52}
      - {t: 3, x: 2.0, y: 0.52}
  - name: scholar
    puppet: ../../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 1
    avoid: [ladyy]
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
