scriptmotion: 1
path:
  through: [[0.94, 0, 0.342], [0.559, 0, -0.073], [-0.381, 0, -0.415], [-0.94, 0, -0.342], [-0.559, 0, 0.073], [0.381, 0, 0.415]]
  closed: true
timing:
  through: [[0, 0], [1, 1.5]]
  distance: fraction
  repeat: 1000000000
