# Scene 02: a turntable turning at a constant rate with a slider moving radially on it, and a
# pin at a fixed radius: the closed forms of a rotating frame. Units: m and s.
#
#   scriptmotion eval specs/scenes/02_turntable_slider.yaml --at 1,2.5 --body slider
#
# The table turns about z at W = pi/2 rad/s (a quarter turn per second): rotation.through with
# a key every 90 degrees, one per second, and start and end angular velocities W z. The constant
# rate is then the interpolant (the rotation spline reproduces a constant-rate turn about a
# fixed axis, which meets every key and both end rates), so omega = W z and alpha = 0 up to the
# key solver's tolerance (measured by tests/test_scene.cpp: |omega - W z| ~ 1e-15 rad/s). The
# table stands on a linear stage moving at a constant 0.05 m/s along x (a_table = 0), which
# changes no acceleration below.
#
# Closed forms (d = a body's position less the table's, in the world frame; R = the table's
# rotation, angle W t about z):
#   pin (fixed radius 0.3 m, rising 0.05 m/s along z: parallel to omega, so no Coriolis term):
#     a = -W^2 d_radial: |a| = W^2 0.3 = 0.7402203300817018 m/s^2, towards the axis.
#   slider (its own position (0.1 + c t, 0, 0.05) in the table's frame, c = 0.1 m/s):
#     v = v_table + W z x d + R (c, 0, 0),
#     a = -W^2 d_radial + 2 W z x R (c, 0, 0): centripetal + Coriolis, |Coriolis| = 2 W c = 0.3141592653589793 m/s^2.
#   At t = 1 (R = a quarter turn: table x along world y): slider at radius 0.2, d = (0, 0.2, 0.05),
#     centripetal = (0, -0.4934802200544679, 0), Coriolis = 2 W z x (0, 0.1, 0) = (-0.3141592653589793, 0, 0),
#     a = (-0.3141592653589793, -0.4934802200544679, 0).
#   At t = 2.5 (R = 225 degrees: table x along (-1, -1, 0)/sqrt 2): slider at radius 0.35,
#     centripetal = -W^2 0.35 (-1, -1, 0)/sqrt 2 = (0.6106506174684019, 0.6106506174684019, 0),
#     Coriolis = 2 W c z x (-1, -1, 0)/sqrt 2 = (0.2221441469079183, -0.2221441469079183, 0),
#     a = (0.8327947643763202, 0.3885064705604836, 0).
# tests/scene_independent.py checks these against eval's output.
scriptmotion: 1
name: turntable_slider

bodies:
  table:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 4, p: [0.2, 0, 0]}]   # the stage: 0.05 m/s along x
    rotation:
      through:
        - {t: 0, axis: [0, 0, 1], angle_deg: 0}
        - {t: 1, axis: [0, 0, 1], angle_deg: 90}
        - {t: 2, axis: [0, 0, 1], angle_deg: 180}
        - {t: 3, axis: [0, 0, 1], angle_deg: 270}
        - {t: 4, axis: [0, 0, 1], angle_deg: 360}
      start_angular_velocity: [0, 0, 1.5707963267948966]   # pi/2
      end_angular_velocity: [0, 0, 1.5707963267948966]

  pin:
    parent: table
    keys: [{t: 0, p: [0, 0.3, 0]}, {t: 4, p: [0, 0.3, 0.2]}]

  slider:
    parent: table
    keys: [{t: 0, p: [0.1, 0, 0.05]}, {t: 4, p: [0.5, 0, 0.05]}]   # c = 0.1 m/s along the table's x
