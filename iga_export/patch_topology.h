#pragma once
// Patch corners, faces and interfaces of a multipatch: the index bookkeeping the
// formats need (MFEM numbers patch corners globally, GeoPDEs and G+Smo give
// interfaces with orientation) and the geometric check that an interface is real.
//
// Local corner c of a patch is (i, j, k) = (c & 1, (c >> 1) & 1, c >> 2) in
// normalized parameters (u fastest), G+Smo's corner order.
#include <array>
#include <vector>

#include "spline/multipatch.h"

namespace hexsweep::iga {

using CornerIds = std::array<int, 8>;  // global vertex id of each local corner

// The two tangential directions of a side, increasing (u=const -> (v,w), ...).
std::array<int, 2> face_tangents(int side);

// Local corner index of the face point with face coordinates (x, y) in {0,1}
// along face_tangents(side).
int face_corner(int side, int x, int y);

// Maps normalized parameters t (on patch a's side) to normalized parameters of
// patch b through the interface orientation.
Vec3 map_across(const PatchInterface& f, const Vec3& t_a);

// Global corner ids induced by the interfaces (union of corners glued by them),
// numbered 0.. in order of first appearance (patch 0 corner 0 first).
std::vector<CornerIds> corner_ids_from_interfaces(const Multipatch& multipatch);

// Global corner ids from geometry: corners closer than `tol` get one id.
std::vector<CornerIds> corner_ids_from_geometry(const Multipatch& multipatch, double tol);

// Interfaces and boundary faces from corner ids: two patch faces with the same
// four distinct ids form an interface (orientation from the corner
// correspondence), faces used once are boundary. Returns false (outputs
// untouched) if some face is shared by more than two patches or two faces of
// one face have repeated ids, i.e. the corners do not describe a conforming
// multipatch.
bool topology_from_corner_ids(const std::vector<CornerIds>& ids, std::vector<PatchInterface>& interfaces,
                              std::vector<PatchBoundary>& boundary);

// Largest distance |x_a(t) - x_b(map(t))| over an n x n grid on the shared face.
double interface_mismatch(const Multipatch& multipatch, const PatchInterface& f, int n = 7);

}  // namespace hexsweep::iga
