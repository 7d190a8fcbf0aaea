# Drawing new cloth (thesis fig. 2.1, 2.10): in creation mode a closed rectangular
# stroke makes a cloth, an unclosed stroke is rejected, and a second cloth drawn
# over the first lies on top of it.
name: cloth_draw
app: cloth
description: Draw a cloth, have an open stroke rejected, draw a second on top.
time_limit: 6.0
operator:
  - mode: create
  - stroke:
      path: [[-0.3, -0.2], [0.1, -0.2], [0.1, 0.15], [-0.3, 0.15], [-0.3, -0.19]]
      duration: 1.2
  - wait: 0.3
  - stroke:
      path: [[0.2, -0.2], [0.4, -0.2], [0.4, 0.2]]
      duration: 0.8
  - wait: 0.3
  - stroke:
      path: [[-0.1, -0.1], [0.3, -0.1], [0.3, 0.25], [-0.1, 0.25], [-0.1, -0.09]]
      duration: 1.2
  - wait: 0.5
  - mode: manipulate
  - wait: 1.0
success:
  - {measure: cloth_count, min: 2, max: 2}
  - {measure: creations_rejected, min: 1, max: 1}
  - {name: second_on_top, measure: layer_rank, cloth: 1, min: 1}
  - {measure: finite, min: 1}
camera: {lookat: [0, 0, 0], distance: 1.2, azimuth: 90, elevation: -60}
