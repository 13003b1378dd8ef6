# Scene 01: a part feeder: the vibrating tray of example 06 and a gate carried by it. Units:
# mm and s.
#
#   scriptmotion eval specs/scenes/01_feeder_tray_gate.yaml --rate 5000 --to 0.1
#   scriptmotion eval specs/scenes/01_feeder_tray_gate.yaml --body gate --frame parent --rate 5000 --to 0.1
#
# The tray runs its small tilted ellipse (2 mm by 0.6 mm, 50 Hz) 50 times: 1 s of motion. The
# gate is a flap hinged on the tray's exit edge, 120 mm ahead of the tray's origin: it is carried
# by the tray (`parent: tray`), so its path, timing and rotation below are in the tray's frame
# and it shakes with the tray exactly: its world velocity is the tray's plus the tray's turn
# (none here: the tray does not rotate) plus its own, v = v_tray + w_tray x d + R v_gate, and
# its acceleration picks up the tray's 50 Hz shake: the tray goes round its ellipse at a constant
# 220 mm/s, so its acceleration is v^2 times the curvature, from 2e4 mm/s^2 on the flat sides to
# 7.8e5 mm/s^2 (80 g) at the tight ends, which dwarfs the gate's own (at most 1.1e3 mm/s^2).
#
# The gate lifts 8 mm along the tray's z while its flap turns 60 degrees about the tray's y (the
# hinge axis), to let a part through, and comes down again by t = 1: its linkage swings it round
# a small loop (up 2 mm behind its rest point, down 2 mm ahead of it), so the path never
# reverses (a path that went straight up and back down would have a cusp at the top, which the
# tool refuses). It starts and ends at rest (ease_in_out, and rotation keys at zero end rates).
scriptmotion: 1
name: feeder_tray_gate
units: {length: mm}

bodies:
  tray:
    path:
      through:
        - [0.940, 0, 0.342]    # the ellipse (cos a, 0, 0.3 sin a), a = 0, -60, ..., -300 degrees,
        - [0.559, 0, -0.073]   # turned 20 degrees about y (as example 06)
        - [-0.381, 0, -0.415]
        - [-0.940, 0, -0.342]
        - [-0.559, 0, 0.073]
        - [0.381, 0, 0.415]
      closed: true
    timing:
      constant_speed: {start: 0, duration: 0.02}
      repeat: 50

  gate:
    parent: tray               # everything below is in the tray's frame
    path:
      through: [[120, 0, 10], [118, 0, 14], [120, 0, 18], [122, 0, 14]]
      closed: true             # one lap of the loop, back to where it started
    timing:
      ease_in_out: {start: 0, duration: 1}
    rotation:
      through:                 # the flap, about the hinge (the tray's y)
        - {t: 0, axis: [0, 1, 0], angle_deg: 0}
        - {t: 0.5, axis: [0, 1, 0], angle_deg: -60}
        - {t: 1, axis: [0, 1, 0], angle_deg: 0}
