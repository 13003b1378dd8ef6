# expect: 8:27: error: timing.ease_in_out.duration: the jerk S''' could reach about 3.6e+161 length units per time unit cubed, above the 1e150 whose square a double holds; choose larger length units or smaller time units
# An ease in-out of 1e-20 along a straight path 3e100 long: S''' = 12 L / D^3, about 3.6e161.
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1e100, 0, 0], [2e100, 0, 0], [3e100, 0, 0]]
timing:
  ease_in_out: {duration: 1e-20}
