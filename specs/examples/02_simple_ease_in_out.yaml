# 02: the same path, but starting and stopping at rest (ease in, ease out).
#
#   scriptmotion eval specs/examples/02_simple_ease_in_out.yaml --samples 9
#
# ease_in_out is the article's ease-in-ease-out velocity spline: the distance along the
# path is s(t) = L (3x^2 - 2x^3) with x = (t - start) / duration, so the speed is zero at
# both ends and greatest (1.5 L / duration) half way.
scriptmotion: 1
name: simple_ease

path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]

timing:
  ease_in_out: {start: 0, duration: 4}
