# expect: 8:5: error: bodies.b: its time range [3, 4] does not overlap the time range [0, 2] of body 'a': a scene is evaluated where every body is defined (the intersection of their time ranges), so the ranges must overlap by more than an instant
# A scene is evaluated where every body is defined: these ranges, [0, 2] and [3, 4], do not meet.
scriptmotion: 1
bodies:
  a:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
  b:
    keys: [{t: 3, p: [0, 0, 0]}, {t: 4, p: [1, 0, 0]}]
