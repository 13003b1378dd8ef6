# 01: the smallest useful spec, a cubic B-spline path run at constant speed.
#
#   scriptmotion eval specs/examples/01_simple_constant_speed.yaml --dt 0.25
#
# The path is the article's "simple space spline": four control points, one cubic piece.
# A clamped cubic B-spline starts at its first control point and ends at its last; the
# middle two only pull the curve towards them.
scriptmotion: 1            # the spec format version: always 1 for now
name: simple_constant      # names the body in JSON and glTF output

path:
  bspline:
    points:                # control points [x, y, z], in your own length unit
      - [0, 0, 0]
      - [1, 2, 0]
      - [3, 3, 1]
      - [4, 1, 2]
    # degree: 3 and clamped uniform knots are the defaults.

timing:
  # The body covers the whole path at one constant speed (path length / duration).
  # The tool re-parameterises the path by arc length, so the speed really is constant.
  constant_speed: {start: 0, duration: 4}
