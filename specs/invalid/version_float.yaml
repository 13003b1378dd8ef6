# expect: 2:15: error: scriptmotion: expected the format version, the integer 1, found '1.0'
scriptmotion: 1.0
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
