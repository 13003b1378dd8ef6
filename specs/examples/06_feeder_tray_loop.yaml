# 06: the article's motivating example: the tray of a vibratory part feeder, running a small
# closed loop hundreds of times. Units here: mm and s.
#
#   scriptmotion eval specs/examples/06_feeder_tray_loop.yaml --rate 5000 --to 0.04
#
# The tray goes round a flat ellipse, 2 mm by 0.6 mm, tilted 20 degrees up from the x axis
# (the feed direction): back and down along its lower side, then forward and up along its
# upper side, which throws the parts forward a little on every lap. One lap takes 20 ms
# (50 Hz), and the loop is repeated 300 times: 6 s of motion.
scriptmotion: 1
name: feeder_tray
# Every length below is in millimetres (time is always in seconds): eval --length-unit m writes
# metres, and glTF output is in metres whatever the spec's unit.
units: {length: mm}

path:
  # closed: true makes the curve a periodic C2 loop through the points and back to the first:
  # position, velocity and acceleration agree on both sides of the seam. Do not repeat the
  # first point at the end. On a closed path the distance s may exceed the path length: the
  # body just keeps going round (s is taken modulo the length).
  through:
    - [0.940, 0, 0.342]      # the ellipse (cos a, 0, 0.3 sin a) at a = 0, -60, ..., -300
    - [0.559, 0, -0.073]     # degrees, turned 20 degrees about y
    - [-0.381, 0, -0.415]
    - [-0.940, 0, -0.342]
    - [-0.559, 0, 0.073]
    - [0.381, 0, 0.415]
  closed: true

timing:
  # One lap at constant speed: s from 0 to the loop's length in 0.02 s.
  constant_speed: {start: 0, duration: 0.02}
  # Cycle k covers [0.02 k, 0.02 (k + 1)] with s = s(t - 0.02 k) + k * length. A closed loop
  # at constant speed joins up smoothly, so velocity and acceleration are continuous from
  # lap to lap (validate warns when a repeated timing would jump at the joint).
  repeat: 300
