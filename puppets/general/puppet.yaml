# The general (武将): a warrior in profile, facing +x, in fish-scale armour with a tiger-faced
# belt, broad shoulders, a beard, heavy boots and a helmet whose two pheasant plumes sweep
# back over his head. Height, helmet to sole (plumes above): 0.92 m. Units: metres, degrees.
# Each part is one RGBA image (docs/puppet-format.md): colour = the hide's dye, alpha = how much
# light it stops (0 = carved through). Drawn by tools/make_puppet_images.cpp, which also writes
# this file: `build/make_puppet_images puppets general`.
name: general
joints:
  - id: 1
    name: pelvis
    parent: none
    limits: [-25, 25]
    part:
      name: armour_skirt
      image: parts/armour_skirt.png
      pixels_per_metre: 1200
      pivot_px: [136.8, 112.8]
      draw_order: 4
  - id: 2
    name: torso
    parent: 1
    pivot: [0, 0.085]
    limits: [-20, 30]
    part:
      name: torso_head
      image: parts/torso_head.png
      pixels_per_metre: 1200
      pivot_px: [280.8, 832.8]
      draw_order: 5
  - id: 3
    name: near_upper_arm
    parent: 2
    pivot: [0.01, 0.2]
    limits: [-80, 80]
    part:
      image: parts/near_pauldron.png
      pixels_per_metre: 1200
      pivot_px: [58.8, 34.8]
      draw_order: 6
  - id: 4
    name: near_forearm
    parent: 3
    pivot: [0, -0.17]
    limits: [-10, 110]
    part:
      image: parts/near_vambrace.png
      pixels_per_metre: 1200
      pivot_px: [58.8, 21.6]
      draw_order: 6
  - id: 5
    name: far_upper_arm
    parent: 2
    pivot: [-0.01, 0.2]
    limits: [-80, 80]
    part:
      image: parts/far_pauldron.png
      pixels_per_metre: 1200
      pivot_px: [58.8, 34.8]
      draw_order: 2
  - id: 6
    name: far_forearm
    parent: 5
    pivot: [0, -0.17]
    limits: [-10, 110]
    part:
      image: parts/far_vambrace.png
      pixels_per_metre: 1200
      pivot_px: [58.8, 21.6]
      draw_order: 2
  - id: 7
    name: near_thigh
    parent: 1
    pivot: [0.012, 0]
    limits: [-65, 75]
    pendulum: {length: 0.08, damping: 2.0}
    part:
      image: parts/near_trouser.png
      pixels_per_metre: 1200
      pivot_px: [38.4, 21.6]
      draw_order: 3
  - id: 8
    name: near_shin
    parent: 7
    pivot: [0, -0.16]
    limits: [-115, 5]
    pendulum: {length: 0.095, damping: 2.0}
    part:
      image: parts/near_boot.png
      pixels_per_metre: 1200
      pivot_px: [31.2, 21.6]
      draw_order: 3
  - id: 9
    name: far_thigh
    parent: 1
    pivot: [-0.012, 0]
    limits: [-65, 75]
    pendulum: {length: 0.08, damping: 2.0}
    part:
      image: parts/far_trouser.png
      pixels_per_metre: 1200
      pivot_px: [38.4, 21.6]
      draw_order: 1
  - id: 10
    name: far_shin
    parent: 9
    pivot: [0, -0.16]
    limits: [-115, 5]
    pendulum: {length: 0.095, damping: 2.0}
    part:
      image: parts/far_boot.png
      pixels_per_metre: 1200
      pivot_px: [31.2, 21.6]
      draw_order: 1
# Where the puppeteer's rods hold the puppet.
rods:
  - {joint: 2, at: [0.0, 0.23]}
  - {joint: 4, at: [0.0, -0.21]}
  - {joint: 6, at: [0.0, -0.21]}
contact: {friction: 0.4}
# Props: rigid parts fixed to a joint's part (they collide as that part does).
props:
  - name: sword    # a straight sword held in the near hand
    joint: 4
    at: [0.012, -0.2]
    angle: -35
    part:
      image: parts/sword.png
      pixels_per_metre: 1200
      pivot_px: [48, 439.2]
      draw_order: 7
# Dangling parts: they swing as damped pendulums from the point they hang from.
dangling:
  - name: helmet_tassel    # a red tassel hanging from the back of his helmet
    joint: 2
    at: [-0.085, 0.4]
    limits: [-70, 70]
    pendulum: {length: 0.07, damping: 1.5}
    part:
      image: parts/helmet_tassel.png
      pixels_per_metre: 1200
      pivot_px: [33.6, 12]
      draw_order: 4
