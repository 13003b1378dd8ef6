# expect: 6:13: error: path.bspline.closed: expected true or false, found 'yes'
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
    closed: yes
timing:
  constant_speed: {duration: 4}
