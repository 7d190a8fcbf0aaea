# Sliding a floppy disk 0.2 m by gathering (thesis fig. 3.8/3.9: "sliding a few fingers
# along the table surface until they strike an edge of the object, and then carefully
# pushing the object with these fingers"). The disk is 3.3 mm thin, so the region lies
# on the table (z 0.66): the five fingertips touch down in a line behind the disk's
# near edge, slide along the table into it and push it 0.2 m in a direction drawn from
# the seed (within 15 degrees of +x). The inactive fingers never come down: all five
# are active from the start, so none is left in the rest posture to sweep the disk.
# Criteria: at_goal = disk centre's xy distance from start + 0.2 m (cos a, sin a)
# <= 0.035 m; flat = the disk stays on the table (object_rise within +-5 mm all run:
# not flipped up onto a fingertip, not pushed off); longest_stall_s <= 1 s; finite.
# IK: pre_wave. This script was tuned on the IK before issue 11 (objects in the IK's
# collision world, stall fallbacks, no avoidance): its squeeze depths and finger poses
# fit that solver. With the thesis's known world and avoidance (the default) it
# succeeds on 11/20 of seeds 0..19 (the disk ends 3.5-4.5 cm from the goal)
# Re-scripting it for the default IK is issue 12's work.
name: teleop_slide_floppy_disk
app: teleop
description: Five fingertips sliding on the table strike the floppy disk's edge and push it 0.2 m.
random:
  bx: [0.86, 0.88]
  by: [-0.35, -0.31]
  a: [-15, 15]
time_limit: 8.5
ik: {pre_wave: true}
scene:
  robot: true
  table: true
  objects:
    - {name: floppy_disk, pos: [$bx, $by, 0.66]}
  region: {center: [0.92, -0.33, 0.66], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.085, $by + 0.045]}
  - down: {index: [$bx - 0.08, $by + 0.025]}
  - down: {middle: [$bx - 0.08, $by]}
  - down: {ring: [$bx - 0.08, $by - 0.025]}
  - down: {little: [$bx - 0.08, $by - 0.045]}
  - wait: 0.8
  - move:
      to: {thumb: [$bx - 0.06 + 0.2 * cos(deg($a)), $by + 0.045 + 0.2 * sin(deg($a))],
           index: [$bx - 0.055 + 0.2 * cos(deg($a)), $by + 0.025 + 0.2 * sin(deg($a))],
           middle: [$bx - 0.055 + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))],
           ring: [$bx - 0.055 + 0.2 * cos(deg($a)), $by - 0.025 + 0.2 * sin(deg($a))],
           little: [$bx - 0.055 + 0.2 * cos(deg($a)), $by - 0.045 + 0.2 * sin(deg($a))]}
      duration: 5.0
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: at_goal, measure: object_goal_distance, object: floppy_disk,
     goal: [$bx + 0.2 * cos(deg($a)), $by + 0.2 * sin(deg($a))], max: 0.035}
  - {name: flat_low, measure: object_rise, object: floppy_disk, during: [0, 8.5], min: -0.005}
  - {name: flat_high, measure: object_rise, object: floppy_disk, during: [0, 8.5], max: 0.005}
  - {measure: longest_stall_s, max: 1.0}
  - {measure: finite, min: 1}
camera: {lookat: [0.95, -0.33, 0.68], distance: 0.8, azimuth: 200, elevation: -40}
