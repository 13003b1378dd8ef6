# 09: a shuttle that goes out along an open path and back, ten times: `repeat` on an open path.
#
#   scriptmotion eval specs/examples/09_out_and_back_repeat.yaml --samples 41 --columns t,px,pz,s,speed
#
# A pick-and-place arm: lift, carry 0.4 m, lower, then the same way back. Units: m and s.
scriptmotion: 1
name: out_and_back

path:
  through: [[0, 0, 0], [0.05, 0, 0.08], [0.2, 0, 0.12], [0.35, 0, 0.08], [0.4, 0, 0]]

timing:
  # Out in 1 s and back in 1 s, at rest at both ends: s is a fraction of the path length.
  # Where s turns back (t = 1), validate warns that the body reverses along the path: here
  # that is the point.
  through: [[0, 0], [1, 1], [2, 0]]
  distance: fraction
  start_speed: 0
  end_speed: 0
  # On an open path a repeated cycle must end where it starts (s_end = s_start), or the body
  # would jump back to the start: anything else is an error. The cycle's end matches its
  # start in speed (0) and acceleration, so the ten cycles join smoothly.
  repeat: 10
