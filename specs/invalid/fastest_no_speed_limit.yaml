# expect: 5:12: error: timing.fastest: expected a speed limit, 'max_speed' or 'axis_speed' (without one the fastest timing has no finite speed)
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {max_acceleration: 2}
