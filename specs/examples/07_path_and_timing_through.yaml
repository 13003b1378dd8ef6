# 07: a path through waypoints and a timing through (t, s) keys, both C2 cubics that pass
# through the values given, like a spline tool's "interpolate" mode.
#
#   scriptmotion eval specs/examples/07_path_and_timing_through.yaml --samples 41 --columns t,px,py,pz,s,speed
#
# path.through is defined exactly, so that anyone can reproduce it: the parameters are
# u_0 = 0, u_{i+1} = u_i + |p_{i+1} - p_i|^alpha (alpha = 0 uniform, 1 chord, 0.5
# centripetal), and each coordinate is the C2 cubic through p_i at u_i with zero second
# derivative at both ends: scipy.interpolate.CubicSpline(u, p, bc_type='natural').
scriptmotion: 1
name: through_waypoints

path:
  through: [[0, 0, 0], [2, 1, 0], [3, 3, 0.5], [2, 5, 1], [4, 6, 1]]
  parameterization: chord      # chord length: pieces as long as the gaps between points

timing:
  # s(t) is the C2 cubic through these (t, s) keys, with breakpoints at the key times:
  # CubicSpline(t, s) with natural ends, or clamped where start_speed / end_speed is given.
  # With distance: fraction, s is a fraction of the path length (0 start, 1 end), and so are
  # the speeds (per time unit). s must stay within [0, 1] between the keys too: the tool
  # checks every piece exactly and refuses a timing that overshoots an end of the path.
  through:
    - [0, 0]
    - [1.5, 0.2]
    - [3, 0.6]
    - [5, 1]
  distance: fraction
  start_speed: 0               # leave from rest; the end is natural (s'' = 0): it arrives moving
