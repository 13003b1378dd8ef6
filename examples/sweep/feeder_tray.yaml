# The tray of a vibratory part feeder, for examples/sweep/sweep.py: a small closed ellipse, in
# metres, run at constant speed lap after lap. The sweep changes it with overrides only (the
# --set KEY.PATH=VALUE of scriptmotion(1)):
#   path.through                    the ellipse's points: its amplitude (half its long axis) and
#                                   its angle up from the feed direction x (the "tray angle")
#   timing.constant_speed.duration  one lap: 1 / frequency
#   timing.repeat                   laps, so that every variant runs about as long
# As written: 1 mm amplitude, 20 degrees, 50 Hz, 10 laps (0.2 s).
scriptmotion: 1
name: feeder_tray
path:
  through:
    - [0.000940, 0, 0.000342]   # (A cos a, 0, 0.3 A sin a), a = 0, -60, ..., -300 degrees,
    - [0.000559, 0, -0.000073]  # turned 20 degrees about y
    - [-0.000381, 0, -0.000415]
    - [-0.000940, 0, -0.000342]
    - [-0.000559, 0, 0.000073]
    - [0.000381, 0, 0.000415]
  closed: true
timing:
  constant_speed: {start: 0, duration: 0.02}
  repeat: 10
