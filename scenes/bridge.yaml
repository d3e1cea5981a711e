# Figure 9(a) of the paper: the scholar walks over an arched bridge.
# Only the ground and the bridge share the scholar's layer ("stage"), so only they are
# obstacles; the railing (on the screen, in a layer of its own), the willow, the pavilion, the
# reeds and the far hills never collide.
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
  - {name: trees, depth: 0.2}
  - {name: stage, depth: 0.0}
  - {name: rail, depth: 0.0}    # the bridge's railing: on the screen, but no obstacle
  - {name: decor, depth: 0.0}   # the carved look of the stage's obstacles: on the screen, no obstacle
objects:
  - {name: far_hills, layer: hills, image: scenery/bridge_hills.png, pixels_per_metre: 200, position: [-0.004, 0.196]}
  # Carved scenery drawn by tools/make_puppet_images.cpp (`build/make_puppet_images --scenery
  # scenes/scenery`): a willow with carved leaves and a pavilion with lattice windows.
  - {name: willow, layer: trees, image: scenery/willow.png, pixels_per_metre: 300, position: [2.296, 0.246], opacity: 0.9}
  - {name: pavilion, layer: trees, image: scenery/pavilion.png, pixels_per_metre: 300, position: [0.376, 0.246], opacity: 0.9}
  - {name: reeds, layer: trees, image: scenery/reeds.png, pixels_per_metre: 300, position: [1.046, 0.096]}
  - name: ground_left
    layer: stage
    polygon: [[0.0, 0.0], [1.0, 0.0], [1.0, 0.25], [0.0, 0.25]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
  - name: ground_right
    layer: stage
    polygon: [[2.2, 0.0], [3.2, 0.0], [3.2, 0.25], [2.2, 0.25]]
    opacity: 0    # collision outline only: drawn by its carved image on the decor layer
  - name: bridge
    layer: stage
    # A humped deck over an arch: concave underneath.
    polygon: [[0.85, 0.25], [1.1, 0.34], [1.35, 0.41], [1.6, 0.44], [1.85, 0.41], [2.1, 0.34], [2.35, 0.25],
              [2.35, 0.2], [2.1, 0.28], [1.95, 0.3], [1.85, 0.22], [1.6, 0.12], [1.35, 0.22],
              [1.25, 0.3], [1.1, 0.28], [0.85, 0.2]]
    texture: textures/wood.png
    colour: [0.4, 0.25, 0.12]
    draw_order: 1
  - {name: railing, layer: rail, image: scenery/railing.png, pixels_per_metre: 500, position: [0.856, 0.246]}
  # The two banks' carved look (their polygons above are their collision outlines).
  - {name: ground_look, layer: decor, image: scenery/bridge_ground.png, pixels_per_metre: 500, position: [-0.004, -0.004]}
actors:
  - name: scholar
    puppet: ../puppets/scholar/puppet.yaml
    layer: stage
    draw_order: 10
    keyframes:
      - {t: 0, x: 0.35, y: 0.6}
      - {t: 10, x: 2.85, y: 0.6}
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
# The soundtrack: clips synthesised by tools/make_bridge_sound.cpp (build/make_bridge_sound
# scenes/sound rewrites them): a gong to open, woodblock strokes as the scholar sets off, a
# plucked line while he crosses, and a second gong whose ring the film's end fades out.
audio:
  - {file: sound/gong.flac, start: 0.0, gain: -2, fade_out: 1.5}
  - {file: sound/woodblock.wav, start: 1.2, gain: -6}
  - {file: sound/woodblock.wav, start: 1.6, gain: -8}
  - {file: sound/woodblock.wav, start: 2.0, gain: -6}
  - {file: sound/pluck.mp3, start: 2.4, gain: -1, fade_in: 0.05, fade_out: 0.8}
  - {file: sound/gong.flac, start: 8.6, gain: -5}
captions:
  - {t: 1.0, until: 4.0, text: "书生过桥"}
  - {t: 5.0, until: 8.5, text: "小桥流水，缓步而行"}
