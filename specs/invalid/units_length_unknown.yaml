# expect: 3:17: error: units.length: expected a length unit: m, cm, mm, in or ft, found 'km'
scriptmotion: 1
units: {length: km}
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
