# expect: 8:5: error: rotation.through: rotation keys at absolute times cannot be combined with timing.fastest, whose duration is solved for: use follow_path, look_at or fixed, or a timing with a known duration
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {max_speed: 1}
rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}
    - {t: 1, q: [0, 0, 0, 1]}
