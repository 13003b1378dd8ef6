# expect: 5:3: error: bodies: the body name 'tray 1' is not a valid name: use 1 to 64 letters, digits, '_', '-' or '.' (it is a column value in eval's outputs)
# Body names are 1 to 64 of A-Z a-z 0-9 _ - . (a name is a column value in eval's outputs).
scriptmotion: 1
bodies:
  "tray 1":
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
