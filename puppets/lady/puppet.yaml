# The lady (旦): a shadow-play heroine in profile, facing +x. A long pleated skirt hangs to
# her small shoes (her steps are short), a carved cloud collar lies on her shoulders, water
# sleeves fall past her hands, and her bun carries a phoenix pin, flowers and pearls.
# Height, ornaments to sole: 0.80 m. Units: metres and degrees.
# Each part is one RGBA image (docs/puppet-format.md): colour = the hide's dye, alpha = how much
# light it stops (0 = carved through). Drawn by tools/make_puppet_images.cpp, which also writes
# this file: `build/make_puppet_images puppets lady`.
name: lady
joints:
  - id: 1
    name: pelvis
    parent: none
    limits: [-20, 20]
    part:
      name: skirt
      image: parts/skirt.png
      pixels_per_metre: 1200
      pivot_px: [136.8, 100.8]
      draw_order: 4
  - id: 2
    name: torso
    parent: 1
    pivot: [0, 0.07]
    limits: [-20, 25]
    part:
      name: torso_head
      image: parts/torso_head.png
      pixels_per_metre: 1200
      pivot_px: [184.8, 508.8]
      draw_order: 5
  - id: 3
    name: near_upper_arm
    parent: 2
    pivot: [0.005, 0.165]
    limits: [-70, 70]
    part:
      image: parts/near_sleeve.png
      pixels_per_metre: 1200
      pivot_px: [58.8, 34.8]
      draw_order: 6
  - id: 4
    name: near_forearm
    parent: 3
    pivot: [0, -0.146]
    limits: [-10, 100]
    part:
      image: parts/near_water_sleeve.png
      pixels_per_metre: 1200
      pivot_px: [52.8, 21.6]
      draw_order: 6
  - id: 5
    name: far_upper_arm
    parent: 2
    pivot: [-0.005, 0.165]
    limits: [-70, 70]
    part:
      image: parts/far_sleeve.png
      pixels_per_metre: 1200
      pivot_px: [58.8, 34.8]
      draw_order: 2
  - id: 6
    name: far_forearm
    parent: 5
    pivot: [0, -0.146]
    limits: [-10, 100]
    part:
      image: parts/far_water_sleeve.png
      pixels_per_metre: 1200
      pivot_px: [52.8, 21.6]
      draw_order: 2
  - id: 7
    name: near_thigh
    parent: 1
    pivot: [0.008, 0]
    limits: [-45, 55]
    pendulum: {length: 0.065, damping: 2.0}
    part:
      image: parts/near_trouser.png
      pixels_per_metre: 1200
      pivot_px: [38.4, 21.6]
      draw_order: 3
  - id: 8
    name: near_shin
    parent: 7
    pivot: [0, -0.129]
    limits: [-100, 5]
    pendulum: {length: 0.08, damping: 2.0}
    part:
      image: parts/near_shoe.png
      pixels_per_metre: 1200
      pivot_px: [31.2, 21.6]
      draw_order: 3
  - id: 9
    name: far_thigh
    parent: 1
    pivot: [-0.008, 0]
    limits: [-45, 55]
    pendulum: {length: 0.065, damping: 2.0}
    part:
      image: parts/far_trouser.png
      pixels_per_metre: 1200
      pivot_px: [38.4, 21.6]
      draw_order: 1
  - id: 10
    name: far_shin
    parent: 9
    pivot: [0, -0.129]
    limits: [-100, 5]
    pendulum: {length: 0.08, damping: 2.0}
    part:
      image: parts/far_shoe.png
      pixels_per_metre: 1200
      pivot_px: [31.2, 21.6]
      draw_order: 1
# Where the puppeteer's rods hold the puppet.
rods:
  - {joint: 2, at: [0.0, 0.19]}
  - {joint: 4, at: [0.0, -0.18]}
  - {joint: 6, at: [0.0, -0.18]}
# Small steps: she rides high on her legs and lands softly.
contact: {friction: 0.25, min_swing: 0.25, landing: 0.15}
# Props: rigid parts fixed to a joint's part (they collide as that part does).
props:
  - name: fan    # a folding fan held in the near hand
    joint: 4
    at: [0.012, -0.205]
    angle: -35
    part:
      image: parts/fan.png
      pixels_per_metre: 1200
      pivot_px: [118.8, 127.2]
      draw_order: 7
# Dangling parts: they swing as damped pendulums from the point they hang from.
dangling:
  - name: hair_ribbon    # a ribbon hanging from her bun
    joint: 2
    at: [-0.075, 0.335]
    limits: [-75, 75]
    pendulum: {length: 0.08, damping: 1.2}
    part:
      image: parts/hair_ribbon.png
      pixels_per_metre: 1200
      pivot_px: [40.8, 19.2]
      draw_order: 4
