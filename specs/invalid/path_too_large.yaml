# expect: 6:13: error: path.bspline.points: the path is too large for double precision: the control points of its piece on u in [0, 1] are more than about 1e150 length units apart (the squares of its derivatives would overflow); choose larger units
# Control points 1e150 apart: |dC/dx| = 3e150 on the piece, |C'|^2 near the top of a double.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e150, 0, 0], [1e150, 1e150, 0], [0, 1e150, 1e150]]
timing:
  constant_speed: {duration: 1}
