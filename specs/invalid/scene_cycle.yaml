# expect: 6:13: error: bodies.A.parent: 'A' is carried by 'B', which looks at 'C', which is carried by 'A': a body is evaluated after its parent and the body it looks at, so a chain of them may not come back to a body
# A is carried by B, B looks at C, and C is carried by A: a chain that comes back to A.
scriptmotion: 1
bodies:
  A:
    parent: B
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
  B:
    keys: [{t: 0, p: [0, 5, 0]}, {t: 2, p: [1, 5, 0]}]
    rotation: {look_at: {body: C}}
  C:
    parent: A
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
