#include "cloth/outline_mesh.h"

#include <cmath>
#include <map>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace sticky::cloth {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;

}  // namespace

PolygonMesh meshPolygon(const std::vector<std::array<double, 2>>& poly, double max_edge_m) {
  PolygonMesh out;
  if (poly.size() < 3) {
    out.reason = "a polygon needs three corners";
    return out;
  }
  if (!(max_edge_m > 0) || !std::isfinite(max_edge_m)) {
    out.reason = "the mesh resolution must be > 0";
    return out;
  }
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> corner;
  for (const auto& p : poly) corner.push_back(cdt.insert(Cdt::Point(p[0], p[1])));
  for (size_t k = 0; k < corner.size(); ++k) cdt.insert_constraint(corner[k], corner[(k + 1) % corner.size()]);
  // Refinement without seeds meshes the bounded regions the constraints enclose.
  CGAL::refine_Delaunay_mesh_2(cdt, Criteria(0.125, max_edge_m));
  std::map<const void*, int> index;  // by vertex address (stable while cdt lives)
  auto id = [&](Cdt::Vertex_handle v) {
    auto it = index.find(&*v);
    if (it != index.end()) return it->second;
    const int k = static_cast<int>(out.vertices.size());
    out.vertices.push_back({CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y())});
    index.emplace(&*v, k);
    return k;
  };
  for (auto v : corner) id(v);  // the polygon's corners first, in order
  for (auto f : cdt.finite_face_handles()) {
    if (!f->is_in_domain()) continue;
    out.triangles.push_back({id(f->vertex(0)), id(f->vertex(1)), id(f->vertex(2))});  // CGAL faces are CCW
  }
  if (out.triangles.empty()) {
    out.reason = "the polygon encloses no area";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace sticky::cloth
