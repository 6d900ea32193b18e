#pragma once
// Internal to lib/skeleton2d (include only from .cpp files: CGAL headers): the
// constrained Delaunay triangulation of a polygon with an int per vertex and
// per face, and the flood fill that tells the polygon's faces from the outside.
// Walk faces and vertices (storage order, fixed by the sequence of insertions),
// not finite_edges where the order matters: the edge iterator reports an edge
// from the face with the lower address, so its order changes with the heap
// (patch_map.cpp, same_side_midpoints).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>

namespace hexsweep::cdt2 {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<int, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

// Sets face info to -1 on every face reachable from the infinite face without
// crossing a constrained edge (outside the polygon, infinite faces included)
// and to `inside` on the other (finite) faces. Precondition: inside >= 0.
inline void mark_inside(CDT& cdt, int inside) {
  constexpr int unseen = -2;
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = unseen;
  std::deque<CDT::Face_handle> q{cdt.infinite_face()};
  cdt.infinite_face()->info() = -1;
  while (!q.empty()) {
    auto f = q.front();
    q.pop_front();
    for (int i = 0; i < 3; ++i) {
      auto g = f->neighbor(i);
      if (g->info() != unseen || cdt.is_constrained(CDT::Edge(f, i))) continue;
      g->info() = -1;
      q.push_back(g);
    }
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() == unseen) f->info() = inside;
}

}  // namespace hexsweep::cdt2
