# expect: 8:13: error: bodies.slider.parent: unknown body 'tabel', did you mean 'table'? (the bodies are: 'table', 'slider')
# A body's parent must name a body of the scene (here a typo).
scriptmotion: 1
bodies:
  table:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
  slider:
    parent: tabel
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
