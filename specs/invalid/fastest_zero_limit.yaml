# expect: 7:23: error: timing.fastest.max_acceleration: expected a positive, finite limit, found 0
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest:
    max_speed: 1
    max_acceleration: 0
