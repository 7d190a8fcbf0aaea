# Gather-pushing a book (thesis fig. 3.9): five fingers come down on the table behind
# the book and push it 0.15 m forward. The book's start is drawn from the seed.
name: teleop_gather_push_book
app: teleop
description: Five fingertips behind a book push it 0.2 m across the table.
random:
  bx: [0.93, 0.96]
  by: [-0.36, -0.30]
time_limit: 6.0
scene:
  robot: true
  table: true
  objects:
    - {name: book, pos: [$bx, $by, 0.66]}
  region: {center: [0.87, -0.33, 0.675], half: [0.26, 0.195],
           half_reason: "scripted before issue 12 for a wide region: its fixed carry does not edge-scroll (not yet re-scripted for the pad-sized region)"}
operator:
  - down: {thumb: [$bx - 0.13, $by + 0.06]}
  - down: {index: [$bx - 0.125, $by + 0.03]}
  - down: {middle: [$bx - 0.125, $by + 0.0]}
  - down: {ring: [$bx - 0.125, $by - 0.025]}
  - down: {little: [$bx - 0.125, $by - 0.05]}
  - wait: 1.0
  - move:
      to: {thumb: [$bx + 0.03, $by + 0.06], index: [$bx + 0.035, $by + 0.03], middle: [$bx + 0.035, $by],
           ring: [$bx + 0.035, $by - 0.025], little: [$bx + 0.035, $by - 0.05]}
      duration: 3.0
  - up: [thumb, index, middle, ring, little]
  - wait: 1.0
success:
  - {name: at_goal, measure: object_goal_distance, object: book, goal: [$bx + 0.15, $by], max: 0.04}
  - {measure: longest_stall_s, max: 0.5}
  - {measure: finite, min: 1}
camera: {lookat: [0.85, -0.33, 0.7], distance: 1.2, azimuth: 200, elevation: -35}
