# expect-exit: 1
# parses: yes
# expect: tests/bad-input/turn-into-a-beam.yaml:20:9: error: key frame 2 of actor 'scholar' (t = 3 s, x = 2, y = 0.56) is not a valid pose for the turn (the puppet is flipped here) facing left: part 'torso_head' touches 'beam'; move it (for example raise y) or turn the joints clear, or turn at another key frame (its `facing`)
# Issue 13 (facing): the scholar walks right under a beam's end and walks back; auto facing
# turns him at the second key frame, where his hat, mirrored, would cut into the beam (facing
# right its brim clears it by 2.5 cm behind, its front by 1 cm).
screen: {size: [3.2, 1.8], resolution: [320, 180], fps: 10}
lantern: {position: [1.6, 1.2], distance: 1.0, size: 0.1, colour: [1, 0.8, 0.5], flicker: 0.0}
layers:
  - {name: stage, depth: 0.0}
objects:
  - {name: ground, layer: stage, polygon: [[0, 0], [3.2, 0], [3.2, 0.2], [0, 0.2]]}
  - {name: beam, layer: stage, polygon: [[2.085, 1.01], [3.2, 1.01], [3.2, 1.16], [2.085, 1.16]]}
actors:
  - name: scholar
    puppet: ../../puppets/scholar/puppet.yaml
    layer: stage
    keyframes:
      - {t: 0, x: 1.0, y: 0.56}
      - {t: 3, x: 2.0, y: 0.56}
      - {t: 6, x: 1.0, y: 0.56}
