# Scene 03: a camera on a dolly, looking at a moving subject. Units: m and s.
#
#   scriptmotion eval specs/scenes/03_camera_dolly.yaml --samples 61 --body camera
#   scriptmotion eval specs/scenes/03_camera_dolly.yaml --format gltf -o dolly.gltf
#
# The dolly runs along a curved track; the camera sits on a boom 1.6 m up on it, sliding
# 0.4 m sideways across the dolly during the shot; the subject walks across the set. The camera
# aims its -z axis at the subject (`forward: [0, 0, -1]`) with the world z up: forward is then
# parallel to up, so the camera's up axis defaults to its +y, as a Blender or glTF camera (looks
# down -z, +y up). Its rotation is computed in the world, from the camera's and the subject's
# world positions, velocities and accelerations, so omega and alpha are exact (not finite
# differences of the aim); the dolly's own rotation (follow_path) turns the boom but not the aim.
#
# The scene checks the aim over the whole shot when it is built: the subject never comes
# within 1e-9 times the largest distance from the origin of the camera, and the direction to it never within 1e-6 rad
# of straight up or down (nor within 5 degrees, which would be a warning).
scriptmotion: 1
name: camera_dolly

bodies:
  dolly:
    path: {bspline: {points: [[-4, -6, 0], [-1, -7, 0], [2, -6.5, 0], [5, -5, 0]]}}
    timing: {ease_in_out: {start: 0, duration: 6}}
    rotation:
      follow_path: {forward: [1, 0, 0], up: [0, 0, 1]}   # the dolly faces along its track

  camera:
    parent: dolly                 # in the dolly's frame: x along the track, y to its left
    keys: [{t: 0, p: [0, -0.2, 1.6]}, {t: 6, p: [0, 0.2, 1.6]}]
    rotation:
      look_at: {body: subject, forward: [0, 0, -1], up: [0, 0, 1]}

  subject:
    keys:
      - {t: 0, p: [-3, 0, 1]}
      - {t: 3, p: [0, 1, 1.2]}
      - {t: 6, p: [3, 0, 1]}
