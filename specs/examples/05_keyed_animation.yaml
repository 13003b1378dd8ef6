# 05: the animator's form: "be here at this time". Key positions, hit at exactly their times,
# starting and stopping at rest.
#
#   scriptmotion eval specs/examples/05_keyed_animation.yaml --samples 41
#
# The tool runs a C2 cubic path through the key positions (path.through, see 07), measures
# its arc length S at each key, and times the body along it with a C2 cubic s(t) through the
# (t, S) pairs (timing.through, see 07). So the body is at each p at exactly its t (to about
# 1e-16 of the path length), and velocity and acceleration are continuous everywhere, also
# at the keys: no jolts at the keys, unlike a chain of separate segments.
#
# Rules: at least 2 keys; t strictly increasing; two consecutive keys at the same position are
# an error (to pause, use path + timing with a timing whose speed is zero there). A key may
# also carry an orientation (q, or axis + angle_deg): then every key must have one (see 11).
scriptmotion: 1
name: keyed_animation

keys:
  - {t: 0.0, p: [0, 0, 0]}
  - {t: 1.0, p: [1, 2, 0]}
  - {t: 2.5, p: [3, 3, 1]}
  - {t: 4.0, p: [4, 1, 2]}
  - {t: 5.0, p: [5, 0, 3]}

# Where the path passes the keys: centripetal (the default) keeps the curve close to the
# polyline of the keys without loops or cusps; chord and uniform are the alternatives.
parameterization: centripetal

# Speed along the path at the first and last key, in path length units per time unit.
# 0 starts and ends at rest; leave one out for a natural end (no acceleration there).
start_speed: 0
end_speed: 0
