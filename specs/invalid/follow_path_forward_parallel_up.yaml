# expect: 9:26: error: rotation.follow_path.forward: the forward axis [0, 0, 2] is parallel to up [0, 0, 1]: the body's own up axis is then undefined
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: 0, duration: 4}
rotation:
  follow_path: {forward: [0, 0, 2], up: [0, 0, 1]}
