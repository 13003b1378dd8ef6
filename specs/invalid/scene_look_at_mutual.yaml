# expect: 7:32: error: bodies.a.rotation.look_at.body: 'a' looks at 'b', whose rotation looks back at it: aim one of them at a point or give it another rotation
# Two bodies whose rotations look at each other: neither can be evaluated first.
scriptmotion: 1
bodies:
  a:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 2, p: [1, 0, 0]}]
    rotation: {look_at: {body: b}}
  b:
    keys: [{t: 0, p: [0, 1, 0]}, {t: 2, p: [1, 1, 0]}]
    rotation: {look_at: {body: a}}
