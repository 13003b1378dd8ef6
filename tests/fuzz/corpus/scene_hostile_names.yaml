scriptmotion: 1
bodies:
  a:
    parent: "x\e[31my\u202Ez"
    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]
  b:
    keys: [{t: 0, p: [0, 0, 1]}, {t: 1, p: [1, 0, 1]}]
    rotation: {look_at: {point: [1e200, 0, 0]}}
