# Pin-sliding a floppy disk (thesis fig. 3.8: "landing a number of fingers on the disk
# surface, in an attempt to pin the disk down before moving it"; successful testers
# used "two or more pinning fingers near the center of the disk"). All five fingertips
# land on the disk's top (region z 0.664, just above the disk's top at 0.6633: the fingertip capsules press it, so the
# fingertip-disk friction carries it) and slide 0.2 m in a direction drawn from the
# seed (within 15 degrees of +x). All five are active, so no finger hangs in the rest
# posture to strike the table or the disk.
# Criteria: at_goal = disk centre's xy distance from start + 0.2 m (cos a, sin a)
# <= 0.035 m; flat = object_rise within +-5 mm all run; longest_stall_s <= 0.5 s; finite.
name: teleop_pin_slide_floppy_disk
app: teleop
description: Five fingertips pin a floppy disk to the table and slide it 0.2 m.
random:
  bx: [0.86, 0.87]
  by: [-0.34, -0.32]
  a: [-15, 15]
time_limit: 8.0
scene:
  robot: true
  table: true
  objects:
    - {name: floppy_disk, pos: [$bx, $by, 0.66]}
  region: {center: [0.92, -0.33, 0.664], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.02, $by + 0.035]}
  - down: {index: [$bx + 0.01, $by + 0.018]}
  - down: {middle: [$bx + 0.015, $by]}
  - down: {ring: [$bx + 0.01, $by - 0.018]}
  - down: {little: [$bx, $by - 0.035]}
  - wait: 1.0
  - move:
      to: {thumb: [$bx - 0.02 + 0.2 * cos(deg($a)), $by + 0.035 + 0.2 * sin(deg($a))],
           index: [$bx + 0.01 + 0.2 * cos(deg($a)), $by + 0.018 + 0.2 * sin(deg($a))],
           middle: [$bx + 0.015 + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))],
           ring: [$bx + 0.01 + 0.2 * cos(deg($a)), $by - 0.018 + 0.2 * sin(deg($a))],
           little: [$bx + 0.2 * cos(deg($a)), $by - 0.035 + 0.2 * sin(deg($a))]}
      duration: 4.5
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: at_goal, measure: object_goal_distance, object: floppy_disk,
     goal: [$bx + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))], max: 0.035}
  - {name: flat_low, measure: object_rise, object: floppy_disk, during: [0, 8.0], min: -0.005}
  - {name: flat_high, measure: object_rise, object: floppy_disk, during: [0, 8.0], max: 0.005}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.95, -0.33, 0.68], distance: 0.8, azimuth: 200, elevation: -40}
