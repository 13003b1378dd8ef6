# expect: 6:13: error: path.bspline.points: the path is too large for double precision: the control points of its piece on u in [0, 1] are more than about 1e150 length units apart (the squares of its derivatives would overflow); choose larger units
# Control points 1e200 apart: |C'|^2 would overflow a double, and every velocity would be NaN.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e200, 0, 0], [1e200, 1e200, 0], [0, 1e200, 1e200]]
timing:
  constant_speed: {duration: 1}
