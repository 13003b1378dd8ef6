# expect: 6:11: error: timing.repeat: repeat is not allowed with timing.fastest (it solves one motion from start to end)
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {max_speed: 1, max_acceleration: 2}
  repeat: 2
