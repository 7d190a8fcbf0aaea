# Cloth on a tilted surface (thesis ch. 4: "While we find these modes sufficient for a
# wide range of manipulations, a user may want to control cloth along a user-defined
# arbitrary plane other than the three preset ones. Perhaps, allowing manipulation of
# the control plane by interactively moving the camera might be more intuitive to the
# user."). A ramp turned 30° about y (rising along +x) holds a cloth on its top face.
# With touch_plane: camera the touch plane is the plane through the camera's lookat
# facing the camera; the camera faces the ramp square-on (azimuth 0, elevation -60 =
# -(90° - 30°)) and looks at the top face's centre, so the touch plane is the ramp's
# surface: pad up is up the slope, pad right is -y. One finger of 5 cm holds the
# cloth's middle and slides 10 cm up the slope (the world point 10 cos 30° cm along
# x: a script's [x, y] is the touch plane's point over it). The cloth's centroid must
# rest before the touch, move 10 cm up the slope within 1.5 cm, stay there after the
# release, stay on the surface (within 3 mm along the normal, nothing inside the
# ramp) and not wander sideways. On the floor plane the same drag is horizontal and
# pushes the held cloth into the ramp (test_touch_plane.cpp).
# Two settings beyond the thesis, each with its measured reason: the ramp has static
# friction 1.0 (colliders.h): with §2.4.3's kinetic friction alone a cloth creeps down
# any slope (friction 0.9: the centroid ends 0.9 cm up instead of 10, falling 6 cm in
# the second after the release; 0.5: 7.0 cm, still sliding 1.8 cm/s); and the solver
# is 10 x 4: on the thesis's 5 x 1 the cloth round the finger stretches, lags and
# pulls the held patch back after the release (4.1 cm up, not 10).
name: cloth_slope
app: cloth
description: Drag a cloth 10 cm up a 30° ramp on the touch plane that follows the camera.
time_limit: 2.5
scene:
  touch_plane: camera
  solver: {iterations: 10, substeps: 4}
  region: {half: [0.25, 0.1875]}
  finger_radius: 0.05
  cloths:
    - {center: [-0.002 * sin(deg(30)), 0], z: 0.25 + 0.002 * cos(deg(30)), size: [0.24, 0.24], particles: [13, 13],
       mass: 0.03, axisangle: [0, 1, 0, -30]}
  shapes:
    - {type: box, center: [0.04 * sin(deg(30)), 0, 0.25 - 0.04 * cos(deg(30))], half: [0.3, 0.25, 0.04],
       axisangle: [0, 1, 0, -30], friction: 0.5, static_friction: 1.0}
operator:
  - wait: 0.2
  - down: {a: [0, 0]}
  - move: {to: {a: [0.1 * cos(deg(30)), 0]}, duration: 1.0}
  - up: [a]
  - wait: 0.5
success:
  - {name: rests_before, measure: centroid_shift, along: [cos(deg(30)), 0, sin(deg(30))], at: 0.2, min: -0.002, max: 0.002}
  - {name: up_slope_at_release, measure: centroid_shift, along: [cos(deg(30)), 0, sin(deg(30))], at: 1.25, min: 0.085, max: 0.115}
  - {name: up_slope, measure: centroid_shift, along: [cos(deg(30)), 0, sin(deg(30))], min: 0.085, max: 0.115}
  - {name: off_surface, measure: centroid_shift, along: [-sin(deg(30)), 0, cos(deg(30))], min: -0.003, max: 0.003}
  - {name: sideways, measure: centroid_shift, along: [0, 1, 0], min: -0.01, max: 0.01}
  - {measure: particles_inside, max: 0}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0.25], distance: 1.0, azimuth: 0, elevation: -60}
