# Arbitrarily shaped cloth (thesis ch. 4: "Currently, our system permits only
# rectangular cloths. In future, we would also like to provide support for both
# gesture recognition and modeling of arbitrarily-shaped cloth. Instead of
# representing cloth as a regular grid of vertices, polygonal manifold meshes can be
# used"). With `create: outline` one closed stroke draws an L; it is simplified and
# meshed by CGAL's constrained Delaunay mesher into a cloth of that shape (area
# 0.0675 m²). A figure-eight stroke is refused; two fingers then drag the L.
name: cloth_outline
app: cloth
description: A closed L-shaped stroke becomes an L-shaped cloth; a self-crossing one is refused.
time_limit: 4.0
scene:
  create: outline
operator:
  - mode: create
  - stroke:
      path: [[-0.15, -0.15], [0.15, -0.15], [0.15, 0.0], [0.0, 0.0], [0.0, 0.15], [-0.15, 0.15], [-0.15, -0.15]]
      duration: 1.2
  - wait: 0.2
  - stroke: {path: [[0.2, -0.1], [0.35, 0.05], [0.35, -0.1], [0.2, 0.05], [0.2, -0.1]], duration: 0.8}
  - wait: 0.2
  - mode: manipulate
  - down: {a: [0.1, -0.08], b: [-0.08, 0.1]}
  - move: {to: {a: [0.2, -0.08], b: [0.02, 0.1]}, duration: 1.0}
  - up: [a, b]
  - wait: 0.5
success:
  - {measure: cloth_count, min: 1, max: 1}
  - {measure: creations_rejected, min: 1, max: 1}
  - {name: l_area, measure: cloth_area, min: 0.0668, max: 0.0682, at: 2.5}
  - {measure: pieces, min: 1, max: 1}
  - {measure: finite, min: 1}
camera: {lookat: [0.05, 0, 0], distance: 1.1, azimuth: 90, elevation: -60}
