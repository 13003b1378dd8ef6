# A feeder tray carrying loose parts from the pick station to the place station as fast as
# they allow: the parts ride on the tray by friction alone, so they slip as soon as the
# tray's whole acceleration (along the path and across it, in the turns) passes mu g.
#
#   scriptmotion plan specs/fastest/feeder_fastest.yaml      # the solved timing, with its maxima
#   scriptmotion info specs/fastest/feeder_fastest.yaml      # max acceleration 3924 (mm/s^2), and
#                                                            # what binds: each limit's max, where, when, how long
#   scriptmotion plot specs/fastest/feeder_fastest.yaml -o feeder.svg   # |v| and |a| against the limits
#   tests/python/test_engines.py runs it (in metres) in MuJoCo: the box rides it within 0.05 mm
#
# Units: mm and s (g = 9810 mm/s^2).
scriptmotion: 1
name: feeder_tray_fastest
units: {length: mm}

path:
  # Out of the pick station, round the conveyor's guard and into the place station, in the
  # horizontal plane (the tray never tilts: rotation stays fixed).
  through:
    - [0, 0, 0]
    - [120, 10, 0]
    - [200, 80, 0]
    - [260, 180, 0]
    - [360, 220, 0]
    - [480, 200, 0]

timing:
  fastest:
    # mu = 0.8 between the parts and the tray; half of mu g is allowed, a factor of 2 for the
    # friction coefficient's spread and the tray's vibration: 0.5 * 0.8 * 9810 = 3924 mm/s^2.
    max_acceleration: 3924
    max_speed: 400            # the drive's top speed, mm/s
    # start_speed and end_speed default to 0: rest at both stations.
