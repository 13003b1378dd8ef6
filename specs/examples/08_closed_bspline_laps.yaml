# 08: a closed B-spline loop, driven round it twice by a timing that speeds up and slows down.
#
#   scriptmotion eval specs/examples/08_closed_bspline_laps.yaml --samples 41 --columns t,px,py,s,u,speed
#
# closed: true under bspline makes a periodic B-spline: uniform knots, and the first `degree`
# control points wrapped round to the end, so the curve is a smooth loop that passes near,
# not through, the control points (knots may not be given). Its domain has one piece per
# control point.
scriptmotion: 1
name: closed_bspline_laps

path:
  bspline:
    degree: 3
    closed: true
    points: [[0, 0, 0], [4, 0, 0], [6, 2, 0], [4, 4, 0.5], [0, 4, 0.5], [-2, 2, 0]]

timing:
  # Two laps in 8 time units: on a closed path s may exceed the path length (here s runs
  # to 2 lengths) and is taken modulo the length. It starts and stops at rest.
  through: [[0, 0], [2, 0.35], [4, 1], [6, 1.65], [8, 2]]
  distance: fraction
  start_speed: 0
  end_speed: 0
