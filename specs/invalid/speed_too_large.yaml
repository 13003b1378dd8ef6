# expect: 8:30: error: timing.constant_speed.duration: the speed could reach about 3e+155 length units per time unit, above the 1e150 whose square a double holds; choose larger length units or smaller time units
# A straight path 3e100 long crossed in 1e-55: a speed of 3e155, whose square would overflow.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e100, 0, 0], [2e100, 0, 0], [3e100, 0, 0]]
timing:
  constant_speed: {duration: 1e-55}
