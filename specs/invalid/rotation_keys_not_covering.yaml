# expect: 11:11: error: rotation.through[1].t: the last key is at t = 3, before the motion ends at t = 4: the keys must cover the motion's time range
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {start: 0, duration: 4}
rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}
    - {t: 3, axis: [0, 0, 1], angle_deg: 90}
