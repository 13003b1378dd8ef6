# expect: 5:29: error: path.bspline.points[1][1]: expected a finite number, found '.nan'
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, .nan, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
