# expect: 5:25: error: path.bspline.points[1]: expected a point [x, y, z] (3 numbers), found a list of 2
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
