# expect: 11:20: error: rotation.through[1].axis: the axis [0, 0, 0] has no direction
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: 0, duration: 4}
rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}
    - {t: 4, axis: [0, 0, 0], angle_deg: 90}
