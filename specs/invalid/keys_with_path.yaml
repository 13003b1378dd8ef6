# expect: 4:3: error: path: 'keys' and 'path' + 'timing' are alternative forms: give only one
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
keys:
  - {t: 0, p: [0, 0, 0]}
  - {t: 1, p: [1, 0, 0]}
