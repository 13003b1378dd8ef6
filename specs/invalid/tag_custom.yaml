# expect: 7:19: error: timing.constant_speed: unsupported tag '!speed' (the tags allowed are YAML's own !!str, !!int, !!float, !!bool, !!null, !!seq and !!map, where they fit the value)
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: !speed {duration: 4}
