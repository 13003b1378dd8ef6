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
# its acceleration picks up the tray's 50 Hz shake, whose peak, (2 pi 50)^2 * 1 mm ~ 1e5 mm/s^2
# (10 g), dwarfs the gate's own.
#
# The gate lifts 8 mm along the tray's z (a guide rail) while its flap turns 60 degrees about
# the tray's y (the hinge axis), to let a part through, and closes again by t = 1.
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
    keys:                      # up the rail and down again, at rest at both ends
      - {t: 0, p: [120, 0, 10], axis: [0, 1, 0], angle_deg: 0}
      - {t: 0.5, p: [120, 0, 18], axis: [0, 1, 0], angle_deg: -60}
      - {t: 1, p: [120, 0, 10.5], axis: [0, 1, 0], angle_deg: 0}
    # Orientations on every key make the gate's rotation.through (starting and ending at rest).
