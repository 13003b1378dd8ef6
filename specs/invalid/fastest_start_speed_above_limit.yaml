# expect: 5:51: error: timing.fastest.start_speed: the speed 1.2 is above the speed limit 1.1180339887498947 of max_speed and axis_speed at the start of the path
scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing:
  fastest: {axis_speed: [1, 1, 0.5], start_speed: 1.2}
