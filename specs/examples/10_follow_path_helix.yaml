# 10: a body that faces along its path, like a train car or a camera on a dolly: rotation
# `follow_path` on a rising, helix-like path.
#
#   scriptmotion eval specs/examples/10_follow_path_helix.yaml --samples 25
#   scriptmotion eval specs/examples/10_follow_path_helix.yaml --samples 25 --body-frame
#
# The frame is defined exactly: the body's `forward` axis (here its x axis) points along the
# path's unit tangent T, and its up axis b = forward-free part of `up` (here the body's z axis)
# points to U = normalise(up - (up.T) T), the direction closest to the world's `up` that is
# square to the tangent. So the body banks only as much as the path's climb requires, never
# rolls about T of its own accord, and keeps its "roof" towards `up`.
#
# Orientation columns qw, qx, qy, qz are the unit quaternion w, x, y, z taking body vectors
# to the world (v_world = q v_body q*), sign kept continuous from row to row. wx..wz and
# alphax..alphaz are the exact angular velocity and acceleration in the world frame
# (q' = 0.5 omega q); --body-frame writes q* omega q and q* alpha q instead. They are computed
# from the path's derivatives, not by differencing: omega = Omega(s) ds/dt, where Omega(s)
# is the frame's turn per unit length, built from the curvature.
#
# Two things to know:
# - The angular acceleration needs the third derivative of the path. A cubic path's third
#   derivative is constant on each piece and jumps at its knots, so alpha is continuous
#   between knots but may jump where the body crosses one (omega stays continuous). Use a
#   degree-4 or 5 path if alpha must be continuous too.
# - Where the tangent points along `up` (straight up or down) the roll is undefined. Over the
#   part of the path the body actually travels, a tangent within 1e-6 rad of up is an error
#   that names the time, found exactly (not by sampling); within 5 degrees is a warning.
#   This helix climbs at about 10 degrees, far from that.
scriptmotion: 1
name: follow_path_helix

path:
  bspline:
    # One and a half turns of radius about 2, rising 0.3 per control point.
    points:
      - [2, 0, 0]
      - [1, 1.732, 0.3]
      - [-1, 1.732, 0.6]
      - [-2, 0, 0.9]
      - [-1, -1.732, 1.2]
      - [1, -1.732, 1.5]
      - [2, 0, 1.8]
      - [1, 1.732, 2.1]
      - [-1, 1.732, 2.4]

timing:
  # Starts and ends at rest: omega is zero there, alpha is not (the body starts to turn).
  ease_in_out: {start: 0, duration: 8}

rotation:
  follow_path:
    forward: [1, 0, 0]     # body axis that points along the path (the default)
    up: [0, 0, 1]          # world up (the default); need not be a unit vector
