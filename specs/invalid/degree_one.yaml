# expect: 5:13: error: path.bspline.degree: degree 1 is not allowed (the velocity would jump at every point): use 2, 3, 4 or 5
scriptmotion: 1
path:
  bspline:
    degree: 1
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
