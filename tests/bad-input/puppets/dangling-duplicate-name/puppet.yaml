# The scholar (书生): a Chinese shadow-play puppet in profile, facing +x (to the right).
# Proportions follow real hide puppets: a large head with a scholar's winged hat (about a
# quarter of the height), long arms in wide sleeves that reach the knees, and a robe whose
# skirt hangs over the thighs. Height, hat to sole: 0.85 m. Units: metres and degrees.
# Each part is one RGBA image (docs/puppet-format.md): colour = the hide's dye, alpha = how much
# light it stops (0 = carved through). Drawn by tools/make_puppet_images.cpp, which also writes
# this file: `build/make_puppet_images puppets scholar`.
name: scholar
joints:
  - id: 1
    name: pelvis
    parent: none
    limits: [-25, 25]
    part:
      name: skirt
      image: ../../../../puppets/scholar/parts/skirt.png
      pixels_per_metre: 1200
      pivot_px: [124.8, 112.8]
      draw_order: 4
  - id: 2
    name: torso
    parent: 1
    pivot: [0, 0.08]
    limits: [-20, 30]
    part:
      name: torso_head
      image: ../../../../puppets/scholar/parts/torso_head.png
      pixels_per_metre: 1200
      pivot_px: [184.8, 544.8]
      draw_order: 5
  - id: 3
    name: near_upper_arm
    parent: 2
    pivot: [0.005, 0.19]
    limits: [-70, 70]
    part:
      image: ../../../../puppets/scholar/parts/near_sleeve.png
      pixels_per_metre: 1200
      pivot_px: [46.8, 34.8]
      draw_order: 6
  - id: 4
    name: near_forearm
    parent: 3
    pivot: [0, -0.17]
    limits: [-10, 100]
    part:
      image: ../../../../puppets/scholar/parts/near_cuff.png
      pixels_per_metre: 1200
      pivot_px: [46.8, 21.6]
      draw_order: 6
  - id: 5
    name: far_upper_arm
    parent: 2
    pivot: [-0.005, 0.19]
    limits: [-70, 70]
    part:
      image: ../../../../puppets/scholar/parts/far_sleeve.png
      pixels_per_metre: 1200
      pivot_px: [46.8, 34.8]
      draw_order: 2
  - id: 6
    name: far_forearm
    parent: 5
    pivot: [0, -0.17]
    limits: [-10, 100]
    part:
      image: ../../../../puppets/scholar/parts/far_cuff.png
      pixels_per_metre: 1200
      pivot_px: [46.8, 21.6]
      draw_order: 2
  - id: 7
    name: near_thigh
    parent: 1
    pivot: [0.01, 0]
    limits: [-60, 70]
    pendulum: {length: 0.075, damping: 2.0}
    part:
      image: ../../../../puppets/scholar/parts/near_trouser.png
      pixels_per_metre: 1200
      pivot_px: [38.4, 21.6]
      draw_order: 3
  - id: 8
    name: near_shin
    parent: 7
    pivot: [0, -0.15]
    limits: [-110, 5]
    pendulum: {length: 0.09, damping: 2.0}
    part:
      image: ../../../../puppets/scholar/parts/near_boot.png
      pixels_per_metre: 1200
      pivot_px: [31.2, 21.6]
      draw_order: 3
  - id: 9
    name: far_thigh
    parent: 1
    pivot: [-0.01, 0]
    limits: [-60, 70]
    pendulum: {length: 0.075, damping: 2.0}
    part:
      image: ../../../../puppets/scholar/parts/far_trouser.png
      pixels_per_metre: 1200
      pivot_px: [38.4, 21.6]
      draw_order: 1
  - id: 10
    name: far_shin
    parent: 9
    pivot: [0, -0.15]
    limits: [-110, 5]
    pendulum: {length: 0.09, damping: 2.0}
    part:
      image: ../../../../puppets/scholar/parts/far_boot.png
      pixels_per_metre: 1200
      pivot_px: [31.2, 21.6]
      draw_order: 1
# Where the puppeteer's rods hold the puppet.
rods:
  - {joint: 2, at: [0.0, 0.22]}
  - {joint: 4, at: [0.0, -0.2]}
  - {joint: 6, at: [0.0, -0.2]}
dangling:
  - name: torso_head
    joint: 2
    limits: [-60, 60]
    pendulum: {length: 0.05}
    part:
      image: ../../../../puppets/lady/parts/hair_ribbon.png
      pixels_per_metre: 1200
      pivot_px: [40.8, 19.2]
