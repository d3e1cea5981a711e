# The scene the parse fuzzer parses when an input replaces the puppet file: the least scene that
# still makes the parser check the puppet against it (key frames naming joints, an arm-swing
# pattern over its joints, a layer with one obstacle), so that these inputs' time goes to the
# puppet parser rather than to re-checking the terrain's scenery on every run.
screen: {size: [3.2, 1.8], resolution: [1280, 720], fps: 25}
lantern: {position: [1.6, 1.1], distance: 1.0, size: 0.12}
layers:
  - {name: stage, depth: 0.0}
objects:
  - {name: ground, layer: stage, polygon: [[0.0, 0.0], [3.2, 0.0], [3.2, 0.2], [0.0, 0.2]]}
actors:
  - name: scholar
    puppet: ../puppets/scholar/puppet.yaml
    layer: stage
    keyframes:
      - {t: 0, x: 0.4, y: 0.53, j7: 40, j8: -80, j9: 40, j10: -80}
      - {t: 9, x: 2.7, y: 0.7, theta: 0, j3: 10}
pattern:
  stride: 0.7
  groups:
    - {name: near_arm, joints: [3, 4], limits: [[-30, 30], [0, 25]], start: forward}
    - {name: far_arm, joints: [5, 6], limits: [[-30, 30], [0, 25]], start: back}
