# 04: the advanced path with the article's ease-in-ease-out written out as its velocity
# spline V(v) -> (t, s): the general form, of which ease_in_out is a shorthand.
#
#   scriptmotion eval specs/examples/04_advanced_ease_in_out.yaml --dt 0.1
#
# Each control point is (t, s): a time and a distance along the path. Here the distance is
# given as a fraction of the path length (distance: fraction), so the spec does not need to
# know how long the path is. The single cubic Bezier piece (0,0) (2,0) (4,1) (6,1) is
# exactly `ease_in_out: {start: 0, duration: 6}`.
#
# The times t of the control points must make t(v) strictly increasing everywhere (the
# article's "physically meaningful" condition, checked exactly on every piece).
scriptmotion: 1
name: advanced_ease

path:
  bspline:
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
  bspline:
    points: [[0, 0], [2, 0], [4, 1], [6, 1]]
  distance: fraction
