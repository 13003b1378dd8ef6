# expect: 8:19: error: parameterization: 'parameterization' is an option of the 'keys' form (for 'path' + 'timing', put it under path or timing)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
parameterization: chord
