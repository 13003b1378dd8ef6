# expect: 3:7: error: path: the tag !!seq does not fit a mapping: !!seq is for a list
scriptmotion: 1
path: !!seq
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
