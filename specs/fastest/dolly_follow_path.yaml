# A camera dolly on a curved track, aimed along the track (follow_path), as fast as the shot
# allows: the dolly's speed and acceleration, and the camera's pan rate and its change, which
# show as motion blur and as a jolt in the picture when they pass what the operator would do.
#
#   scriptmotion plan specs/fastest/dolly_follow_path.yaml   # the solved timing, with its maxima
#   scriptmotion info specs/fastest/dolly_follow_path.yaml   # what binds: each limit's max, where, when
#
# Units: m and s.
scriptmotion: 1
name: camera_dolly
units: {length: m}

path:
  # Along the set, round the actor's mark and out the other side; the track rises 0.3 m.
  through:
    - [0, 0, 1.2]
    - [2, 0.3, 1.2]
    - [3.5, 1.5, 1.3]
    - [3.8, 3.2, 1.4]
    - [5.2, 4.2, 1.5]
    - [7, 4, 1.5]

timing:
  fastest:
    max_speed: 1.2                 # the dolly's drive, m/s
    max_acceleration: 1.5          # m/s^2, tangential and centripetal together
    max_angular_speed: 0.5         # the pan rate the shot allows, rad/s
    max_angular_acceleration: 1    # rad/s^2: no jolt in the pan
    # start_speed and end_speed default to 0: the dolly starts and ends at rest.

rotation:
  follow_path: {forward: [1, 0, 0], up: [0, 0, 1]}   # the camera looks along the track, level
