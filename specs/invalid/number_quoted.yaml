# expect: 5:29: error: path.bspline.points[1][1]: expected a number, found the string "2"
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, "2", 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
