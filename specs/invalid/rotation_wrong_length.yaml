# expect: 9:10: error: rotation.fixed: expected a quaternion [w, x, y, z] (4 numbers), found a list of 3
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
rotation:
  fixed: [1, 0, 0]
