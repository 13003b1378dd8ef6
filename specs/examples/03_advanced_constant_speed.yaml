# 03: a longer 3-D path with non-uniform knots, run at constant speed, and a fixed
# orientation of the body.
#
#   scriptmotion eval specs/examples/03_advanced_constant_speed.yaml --rate 50
#
# Eight control points give a cubic of five pieces. Knots are optional; here they are
# given to show the rules: non-decreasing, count = points + degree + 1, and the first and
# last repeated degree + 1 times (clamped) so that the curve starts and ends on the end
# control points. Only the shape of the path matters: the knot range is free.
scriptmotion: 1
name: advanced_constant

path:
  bspline:
    degree: 3
    points:
      - [0, 0, 0]
      - [2, 3, 0]
      - [4, 4, 1]
      - [6, 1, 2]
      - [8, 0, 1]
      - [9, 3, 0]
      - [11, 5, 1]
      - [13, 4, 2]
    knots: [0, 0, 0, 0, 1, 2.5, 3, 4.5, 6, 6, 6, 6]

timing:
  constant_speed: {start: 1, duration: 6}   # the motion's time range is [1, 7]

rotation:
  # A constant orientation, the unit quaternion [w, x, y, z] (normalised by the tool):
  # here 90 degrees about z. Angular velocity and acceleration are zero.
  fixed: [0.7071067811865476, 0, 0, 0.7071067811865476]
