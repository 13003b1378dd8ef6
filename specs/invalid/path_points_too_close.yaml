# expect: 5:35: error: path.through[2]: point 2 is only about 1e-200 length units from point 1, below the 1e-150 that the path's computations hold in a double (they square the distances between points and the path's derivatives); choose smaller units or move the points apart
# Two through points 1e-200 apart: the breakpoint step |p2 - p1|^alpha would underflow.
scriptmotion: 1
path:
  through: [[0, 0, 0], [1, 0, 0], [1, 1e-200, 0], [2, 0, 1]]
timing:
  constant_speed: {duration: 1}
