# expect: 6:13: error: bodies.table.parent: a body cannot be its own parent
# A body cannot carry itself.
scriptmotion: 1
bodies:
  table:
    parent: table
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
