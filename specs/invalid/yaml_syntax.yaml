# expect: 6:1: error: YAML syntax error: end of sequence flow not found
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0]
timing:
  constant_speed: {duration: 4}
