# 11: a body tumbling through key orientations: rotation `through`, a C2 quaternion spline.
#
#   scriptmotion eval specs/examples/11_rotation_through_keys.yaml --samples 41
#
# The orientation passes through every key exactly at its time (to 1e-12 rad), and the
# angular velocity and acceleration are continuous everywhere, also at the keys (C2): no
# jerks at the keys, unlike slerp or squad chains. The curve is Kim, Kim & Shin's cumulative
# cubic B-spline on the rotations, with knots at the key times; the tool solves for its
# control rotations (Newton's method) so that it hits the keys. omega and alpha are exact
# closed forms, in the world frame (q' = 0.5 omega q).
#
# Keys give an orientation either as a quaternion q: [w, x, y, z] (normalised by the tool) or
# as a rotation from the identity: axis (any length) and angle_deg. Consecutive keys are taken
# the short way round, so q and -q are the same key; a step over 170 degrees is warned about,
# because which way is "short" then flips under the smallest change. To spin further than
# 180 degrees between two keys, add keys in between.
#
# Key times must cover the motion's time range (here 0 to 6); they may extend beyond it.
# A C2 curve overshoots a little between unevenly spaced keys, like any cubic spline.
scriptmotion: 1
name: tumbling_through_keys

path:
  bspline:
    points: [[0, 0, 0], [2, 1, 0.5], [4, -1, 1], [6, 0, 1.5]]

timing:
  constant_speed: {start: 0, duration: 6}

rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}                         # identity: body axes = world axes
    - {t: 1.5, axis: [1, 0, 0], angle_deg: 120}       # 120 degrees about x
    - {t: 3, axis: [0, 1, 1], angle_deg: 150}         # 150 degrees about (0, 1, 1)
    - {t: 4, q: [0, 0, 0.6, 0.8]}                     # w first: a half turn about (0, 0.6, 0.8)
    - {t: 6, axis: [0, 0, 1], angle_deg: -90}         # -90 degrees about z
  # World-frame angular velocity at the first and last key [rad per time unit]; default 0,
  # i.e. the body starts and ends at rest. Here it is already spinning about z at the start.
  start_angular_velocity: [0, 0, 1.5]
  end_angular_velocity: [0, 0, 0]
