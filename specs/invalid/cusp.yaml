# expect: 5:13: error: path.bspline.points: the path has a cusp at u = 0.5, position [0.5, 0.75, 0]: its direction reverses there, so the velocity would jump; move the control points apart
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 1, 0], [0, 1, 0], [1, 0, 0]]
timing:
  constant_speed: {duration: 4}
