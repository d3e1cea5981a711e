# expect-exit: 1
# expect: tests/bad-input/avoid-cannot-keep-clear.yaml:30:13: error: actor 'scholar' cannot keep clear of 'lady' at t = 1 s: waiting, slowing down or hurrying (up to twice its pace) along its path does not get it past 'lady' and to its next key frame on time (no timing is clear after t = 2 s); hint: give 'scholar' more time (a later key frame), a key frame that waits, or a path that goes round
# parses: yes
# The scholar avoids the lady, who stands in his way the whole time: no timing gets him past her.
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
      - {t: 0, x: 1.2, y: 0.56}
      - {t: 3, x: 1.2, y: 0.56}
  - name: scholar
    puppet: ../../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 1
    avoid: [lady]
    keyframes:
      - {t: 0, x: 0.5, y: 0.6}
      - {t: 3, x: 1.9, y: 0.6}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
planner:
  seed: 5
  iterations: 20000
