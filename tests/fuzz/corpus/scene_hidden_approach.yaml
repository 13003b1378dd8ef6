scriptmotion: 1
name: hidden_approach
bodies:
  camera:
    path: {through: [[10, 0, 0], [12, 0, 1]]}
    timing: {constant_speed: {start: 0, duration: 4}}
    rotation:
      look_at: {body: probe}
  cart:
    path: {through: [[10, 0, 0], [12, 0, 1]]}
    timing: {constant_speed: {start: 0, duration: 4}}
  probe:
    parent: cart
    path: {through: [[-1, -1, 0], [1, 1, 0]]}
    timing:
      bspline: {points: [[0, 1.3],[0.15, 1.47],[0.3, 1.3],[0.45, 1.47],[0.6, 1.3],[0.75, 1.47],[0.9, 1.3],[1.05, 1.47],[1.2, 1.3],[1.35, 1.47],[1.5, 1.3],[1.65, 1.47],[1.8, 1.3],[1.95, 1.47],[2.1, 1.3],[2.25, 1.47],[2.4, 1.3],[2.55, 1.47],[2.7, 1.3],[2.85, 1.47],[3, 1.3],[3.15, 1.47],[3.3, 1.3],[3.45, 1.47],[3.6, 1.3],[3.65, 1.3],[3.7, 1.3],[3.705, 2.8],[3.75, 2.8],[4, 2.8]]}
