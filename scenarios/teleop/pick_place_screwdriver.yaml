# Screwdriver pick-and-place over 0.4 m (thesis §3.6: "pick-and-place tasks over a
# distance of 0.4m with a screw driver", with the pinch its testers used). The screwdriver
# lies across the hand's path (along y, shaft to +y) in front of the start pose's thumb and
# behind its fingertips, so all five fingertips drop straight down around it: the thumb
# behind the hexagonal handle, index and middle in front, at the centre of mass (2.9 cm
# from the handle's centre towards the shaft, so the pinch carries no gravity torque);
# ring lands 4 cm in front of the handle and little beyond its end, active only so they
# do not hang in the rest posture over the handle (a little finger 3.5 cm in front of
# it, nearer the handle's end, met the lifted handle with its middle link and stalled
# the set-down for 1.2 s). The thumb's tip site closes to 2.2 cm behind the handle's axis
# and index and middle to 0.9 cm in front of it (the horizontal thumb's front end is
# ~1.9 cm ahead of its tip site; the handle is 1.5 cm to its corners): a firm squeeze.
# The device tilts up 18 degrees (the region and the pinch rise ~5.5 cm), the five
# touches carry it 0.4 m in a direction drawn from the seed (80-110 degrees to the right
# of +x) with the speed ramped (4 cm in 1 s, 32 cm in 3.2 s, 4 cm in 1 s) so the
# screwdriver is not thrown along the pinch when the carry starts or stops, the device
# tilts down (the region returns to the table) and the fingers lift off. The region
# (0.6 x 0.6 m, centre y -0.5) keeps every touch out of the edge-scroll margin.
# Criteria: carried = handle origin's height gain, worst over the transport (3.0-8.2 s),
# >= 3 cm (measured >= 5.2 cm); at_goal = its xy distance from start + 0.4 m (cos a,
# sin a) at the end <= 0.04 m; set_down = its height gain at the end within +-1 cm
# (lying on the table, not held; turning onto the next flat raises the origin 6.5 mm);
# longest_stall_s <= 0.5 s; finite state.
# Measured: 20/20 seeds 0..19 (lifted >= 4.9 cm all transport, goal error <= 1 cm, no stall).
name: teleop_pick_place_screwdriver
app: teleop
description: Thumb against index and middle pinch a screwdriver at its centre of mass, lift it, carry it 0.4 m and set it down.
random:
  bx: [0.86, 0.87]
  by: [-0.31, -0.29]
  a: [-110, -80]
time_limit: 11.0
scene:
  robot: true
  table: true
  objects:
    - {name: screwdriver, pos: [$bx, $by, 0.66], yaw_deg: 90}
  region: {center: [0.85, -0.50, 0.666], half: [0.3, 0.3],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.05, $by + 0.029]}
  - down: {index: [$bx + 0.03, $by + 0.029]}
  - down: {middle: [$bx + 0.032, $by + 0.007]}
  - down: {ring: [$bx + 0.04, $by - 0.035]}
  - down: {little: [$bx + 0.03, $by - 0.065]}
  - wait: 0.5
  - move: {to: {thumb: [$bx - 0.022, $by + 0.029], index: [$bx + 0.009, $by + 0.029], middle: [$bx + 0.009, $by + 0.007]}, duration: 0.8}
  - wait: 0.3
  - tilt: {pitch_deg: 18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - move:
      to: {thumb: [$bx - 0.022 + 0.04 * cos(deg($a)), $by + 0.029 + 0.04 * sin(deg($a))],
           index: [$bx + 0.009 + 0.04 * cos(deg($a)), $by + 0.029 + 0.04 * sin(deg($a))],
           middle: [$bx + 0.009 + 0.04 * cos(deg($a)), $by + 0.007 + 0.04 * sin(deg($a))],
           ring: [$bx + 0.04 + 0.04 * cos(deg($a)), $by - 0.035 + 0.04 * sin(deg($a))],
           little: [$bx + 0.03 + 0.04 * cos(deg($a)), $by - 0.065 + 0.04 * sin(deg($a))]}
      duration: 1.0
  - move:
      to: {thumb: [$bx - 0.022 + 0.36 * cos(deg($a)), $by + 0.029 + 0.36 * sin(deg($a))],
           index: [$bx + 0.009 + 0.36 * cos(deg($a)), $by + 0.029 + 0.36 * sin(deg($a))],
           middle: [$bx + 0.009 + 0.36 * cos(deg($a)), $by + 0.007 + 0.36 * sin(deg($a))],
           ring: [$bx + 0.04 + 0.36 * cos(deg($a)), $by - 0.035 + 0.36 * sin(deg($a))],
           little: [$bx + 0.03 + 0.36 * cos(deg($a)), $by - 0.065 + 0.36 * sin(deg($a))]}
      duration: 3.2
  - move:
      to: {thumb: [$bx - 0.022 + 0.4 * cos(deg($a)), $by + 0.029 + 0.4 * sin(deg($a))],
           index: [$bx + 0.009 + 0.4 * cos(deg($a)), $by + 0.029 + 0.4 * sin(deg($a))],
           middle: [$bx + 0.009 + 0.4 * cos(deg($a)), $by + 0.007 + 0.4 * sin(deg($a))],
           ring: [$bx + 0.04 + 0.4 * cos(deg($a)), $by - 0.035 + 0.4 * sin(deg($a))],
           little: [$bx + 0.03 + 0.4 * cos(deg($a)), $by - 0.065 + 0.4 * sin(deg($a))]}
      duration: 1.0
  - tilt: {pitch_deg: -18, duration: 0.2}
  - wait: 1.0
  - tilt: {pitch_deg: 0, duration: 0.2}
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: carried, measure: object_rise, object: screwdriver, during: [3.0, 8.2], min: 0.03}
  - {name: at_goal, measure: object_goal_distance, object: screwdriver,
     goal: [$bx + 0.4 * cos(deg($a)), $by + 0.4 * sin(deg($a))], max: 0.04}
  - {name: set_down_low, measure: object_rise, object: screwdriver, min: -0.01}
  - {name: set_down_high, measure: object_rise, object: screwdriver, max: 0.01}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.82, -0.50, 0.68], distance: 0.9, azimuth: 200, elevation: -45}
