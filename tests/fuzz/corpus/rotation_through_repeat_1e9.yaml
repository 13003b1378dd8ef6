scriptmotion: 1
path: {through: [[0, 0, 0], [1, 0, 0], [1, 1, 0]]}
timing:
  through: [[0, 0], [1, 1], [2, 0]]
  distance: fraction
  start_speed: 0
  end_speed: 0
  repeat: 1000000000
rotation:
  through:
    - {t: 0, axis: [0, 0, 1], angle_deg: 0}
    - {t: 1000000000, axis: [0, 0, 1], angle_deg: 90}
    - {t: 2000000000, axis: [0, 0, 1], angle_deg: 180}
