# expect: 9:1: error: a spec is one YAML document, found a second one
scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  constant_speed: {duration: 4}
---
scriptmotion: 1
