# expect: 5:63: error: timing.fastest.start_speed: the start speed 1.5 cannot be met at s = 0 of the path's 5.819838974625091: the acceleration limits allow at most about 0.6598 there (the body could not slow down in time)
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {max_speed: 2, max_acceleration: 0.1, start_speed: 1.5}
