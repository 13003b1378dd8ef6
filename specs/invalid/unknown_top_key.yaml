# expect: 6:1: error: unknown key 'timng', did you mean 'timing'? (expected one of: scriptmotion, name, units, path, timing, keys, rotation, parameterization, start_speed, end_speed, bodies)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timng:
  constant_speed: {duration: 4}
