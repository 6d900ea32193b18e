#pragma once
// The element measure the optimiser raises: Verdict's hex scaled Jacobian
// (minimum over the 8 corner frames and the principal-axes frame of the
// determinant of the normalised frame; DESIGN.md). Inlined here because the
// optimiser evaluates it millions of times on stack arrays; lib/quality's
// hex_scaled_jacobian is the reference and tests/optimize cross-check the two.
#include <algorithm>
#include <cfloat>

#include "mesh/meshes.h"

namespace hexsweep {

inline double frame_quality(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.squaredNorm(), lb = b.squaredNorm(), lc = c.squaredNorm();
  if (la < DBL_MIN || lb < DBL_MIN || lc < DBL_MIN) return 0.0;  // degenerate edge, as Verdict
  return a.cross(b).dot(c) / std::sqrt(la * lb * lc);
}

// p: the 8 VTK-ordered corners.
inline double hex_quality(const Vec3* p) {
  double q = 1.0;
  for (int c = 0; c < 8; ++c) {
    const int* f = hex_topology::corner_frames[c];
    q = std::min(q, frame_quality(p[f[0]] - p[c], p[f[1]] - p[c], p[f[2]] - p[c]));
  }
  const Vec3 x1 = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  const Vec3 x2 = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  const Vec3 x3 = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  return std::clamp(std::min(q, frame_quality(x1, x2, x3)), -1.0, 1.0);
}

// Smooth tie-breaker for the optimiser: sum over the 9 frames of
// min(frame quality, cap). The scaled Jacobian is the minimum frame, so a
// vertex that does not own the worst corner of its hex sees it as flat; this
// sum still rewards opening that vertex's own corners, which is what lets a
// neighbourhood of vertices untangle a hex together.
inline double hex_soft_quality(const Vec3* p, double cap) {
  double s = 0;
  for (int c = 0; c < 8; ++c) {
    const int* f = hex_topology::corner_frames[c];
    s += std::min(cap, frame_quality(p[f[0]] - p[c], p[f[1]] - p[c], p[f[2]] - p[c]));
  }
  const Vec3 x1 = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  const Vec3 x2 = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  const Vec3 x3 = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  return s + std::min(cap, frame_quality(x1, x2, x3));
}

// Quality of hex h of `mesh`.
inline double hex_quality(const HexMesh& mesh, int h) {
  Vec3 p[8];
  for (int c = 0; c < 8; ++c) p[c] = mesh.V.row(mesh.H(h, c)).transpose();
  return hex_quality(p);
}

}  // namespace hexsweep
