# expect: 2:1: error: missing key 'scriptmotion' (the format version: write 'scriptmotion: 1' first)
name: x
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
