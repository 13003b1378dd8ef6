# expect: 4:7: error: path: 'path' and 'bodies' are alternative forms: in a scene each body carries its own motion (write it under bodies.NAME)
# A spec is a single body (path + timing or keys at the top) or a scene (bodies), not both.
scriptmotion: 1
path: {through: [[0, 0, 0], [1, 0, 0]]}
bodies:
  a:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
