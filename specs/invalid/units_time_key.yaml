# expect: 5:3: error: units: time is always in seconds: 'units' takes only 'length'
scriptmotion: 1
units:
  length: mm
  time: ms
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
