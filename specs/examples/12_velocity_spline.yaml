# 12: a general velocity spline: speed up, cruise, slow down, with a pause in the middle.
#
#   scriptmotion eval specs/examples/12_velocity_spline.yaml --samples 41 --columns t,s,speed
#
# The velocity spline is a 2-D cubic B-spline of (t, s) points. Where consecutive points have
# the same s, the body slows towards rest there; t must keep increasing. Distances are in path
# length units (distance: length, the default), so they must stay within [0, path length];
# the path below is about 5.8 long.
scriptmotion: 1
name: velocity_spline

path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]

timing:
  bspline:
    points:
      - [0, 0]
      - [1, 0]
      - [2, 1.5]
      - [3, 3]
      - [4, 3]
      - [5, 4.5]
      - [6, 5.8]
      - [7, 5.8]
  distance: length
