# expect: 7:13: error: path.bspline.points: the path is too small for double precision at its piece on u in [0, 1]: its derivative |dC/dx| falls to about 1.6e-200 length units at u = 0.4249514557619377, position [7.331031480232428e-201, 3.882725730716143e-201, 7.673932309547798e-202], below the 1e-150 where its square would underflow; choose smaller units, or space the control points more evenly
# Control points 1e-200 apart: a scale problem (|C'|^2 would underflow), not a path whose
# control points coincide.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e-200, 0, 0], [1e-200, 1e-200, 0], [0, 1e-200, 1e-200]]
timing:
  constant_speed: {duration: 1}
