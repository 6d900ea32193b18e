#include "spline/surface_deviation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "geometry/surface_projector.h"
#include "spline/knot_vector.h"
#include "spline/spline_eval.h"

namespace hexsweep {
namespace {

struct FaceSampling {
  int patch = -1, side = -1, t0 = 0, t1 = 0;
  std::vector<double> s0, s1;  // parameters along t0 and t1
  Vec3 param(double x, double y, const SplineVolume& v) const {
    Vec3 u;
    const int d = side / 2;
    u[d] = side_is_max(side) ? domain_hi(v, d) : domain_lo(v, d);
    u[t0] = x;
    u[t1] = y;
    return u;
  }
};

}  // namespace

DeviationResult surface_deviation(const Multipatch& mp, const SurfaceMesh& surface, int samples,
                                  int max_surface_samples) {
  max_surface_samples = std::max(1, max_surface_samples);
  samples = std::max(1, samples);
  const int np = int(mp.patches.size());
  DeviationResult out;
  out.diagonal = bounding_box_diagonal(surface.V);
  out.patch_max.assign(size_t(np), -1.0);
  out.patch_rms.assign(size_t(np), -1.0);
  std::vector<double> psum(size_t(np), 0.0);
  std::vector<long> pcnt(size_t(np), 0);

  // Sample grids of the outer faces and their triangulation.
  std::vector<FaceSampling> faces;
  std::vector<int> first_vertex;
  int nv = 0;
  for (const PatchBoundary& b : mp.boundary) {
    FaceSampling f;
    f.patch = b.patch;
    f.side = b.side;
    const int d = b.side / 2;
    f.t0 = d == 0 ? 1 : 0;
    f.t1 = d == 2 ? 1 : 2;
    f.s0 = element_samples(mp.patches[size_t(b.patch)].basis[size_t(f.t0)], samples);
    f.s1 = element_samples(mp.patches[size_t(b.patch)].basis[size_t(f.t1)], samples);
    first_vertex.push_back(nv);
    nv += int(f.s0.size() * f.s1.size());
    faces.push_back(std::move(f));
  }
  SurfaceMesh sampled;
  sampled.V.resize(nv, 3);
  std::vector<int> vertex_face(static_cast<size_t>(nv));
  Eigen::MatrixX2d vertex_param(nv, 2);
  tbb::parallel_for(size_t(0), faces.size(), [&](size_t fi) {
    const FaceSampling& f = faces[fi];
    const SplineVolume& v = mp.patches[size_t(f.patch)];
    int id = first_vertex[fi];
    for (double y : f.s1)
      for (double x : f.s0) {
        sampled.V.row(id) = evaluate(v, f.param(x, y, v)).transpose();
        vertex_face[size_t(id)] = int(fi);
        vertex_param.row(id) << x, y;
        ++id;
      }
  });
  int nt = 0;
  for (const FaceSampling& f : faces) nt += 2 * int((f.s0.size() - 1) * (f.s1.size() - 1));
  sampled.F.resize(nt, 3);
  std::vector<int> tri_face(static_cast<size_t>(nt));
  int t = 0;
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const int n0 = int(faces[fi].s0.size()), n1 = int(faces[fi].s1.size());
    for (int y = 0; y + 1 < n1; ++y)
      for (int x = 0; x + 1 < n0; ++x) {
        const int a = first_vertex[fi] + x + n0 * y, b = a + 1, c = a + n0 + 1, d = a + n0;
        sampled.F.row(t) << a, b, c;
        tri_face[size_t(t++)] = int(fi);
        sampled.F.row(t) << a, c, d;
        tri_face[size_t(t++)] = int(fi);
      }
  }

  // Side 1: patch samples -> input surface.
  const SurfaceProjector to_surface(surface);
  std::vector<double> d1(static_cast<size_t>(nv));
  tbb::parallel_for(0, nv, [&](int i) { d1[size_t(i)] = std::sqrt(to_surface.squared_distance(sampled.V.row(i).transpose())); });
  double sum = 0, mx = 0;
  long cnt = 0;
  for (int i = 0; i < nv; ++i) {
    const int p = faces[size_t(vertex_face[size_t(i)])].patch;
    out.patch_max[size_t(p)] = std::max(out.patch_max[size_t(p)], d1[size_t(i)]);
    psum[size_t(p)] += d1[size_t(i)] * d1[size_t(i)];
    ++pcnt[size_t(p)];
    sum += d1[size_t(i)] * d1[size_t(i)];
    mx = std::max(mx, d1[size_t(i)]);
    ++cnt;
  }
  out.patch_to_surface_max = mx;

  // Side 2: input surface vertices and centroids -> patch faces (triangulation, then Newton).
  // At most max_surface_samples surface samples (every stride-th of vertices then centroids).
  const long all_samples = long(surface.V.rows() + surface.F.rows());
  const long stride = std::max(1L, (all_samples + max_surface_samples - 1) / max_surface_samples);
  const int ns = int((all_samples + stride - 1) / stride);
  std::vector<double> d2(static_cast<size_t>(ns));
  std::vector<int> d2_patch(static_cast<size_t>(ns));
  if (nt > 0) {
    const SurfaceProjector to_patches(sampled);
    tbb::parallel_for(0, ns, [&](int si) {
      const long i = long(si) * stride;
      Vec3 q;
      if (i < surface.V.rows())
        q = surface.V.row(i).transpose();
      else {
        const int f = i - int(surface.V.rows());
        q = (surface.V.row(surface.F(f, 0)) + surface.V.row(surface.F(f, 1)) + surface.V.row(surface.F(f, 2))).transpose() / 3.0;
      }
      const SurfacePoint sp = to_patches.closest(q);
      const int fi = tri_face[size_t(sp.triangle)];
      const FaceSampling& f = faces[size_t(fi)];
      const SplineVolume& v = mp.patches[size_t(f.patch)];
      // Barycentric parameters of the closest point.
      const Eigen::Vector3i tri = sampled.F.row(sp.triangle);
      const Vec3 A = sampled.V.row(tri[0]), B = sampled.V.row(tri[1]), C = sampled.V.row(tri[2]);
      const Vec3 e0 = B - A, e1 = C - A, r = sp.point - A;
      const double d00 = e0.dot(e0), d01 = e0.dot(e1), d11 = e1.dot(e1), det = d00 * d11 - d01 * d01;
      double bb = det > 0 ? (d11 * e0.dot(r) - d01 * e1.dot(r)) / det : 0, bc = det > 0 ? (d00 * e1.dot(r) - d01 * e0.dot(r)) / det : 0;
      bb = std::clamp(bb, 0.0, 1.0);
      bc = std::clamp(bc, 0.0, 1.0 - bb);
      Eigen::Vector2d s = (1 - bb - bc) * vertex_param.row(tri[0]).transpose() + bb * vertex_param.row(tri[1]).transpose() +
                          bc * vertex_param.row(tri[2]).transpose();
      const double lo0 = domain_lo(v, f.t0), hi0 = domain_hi(v, f.t0), lo1 = domain_lo(v, f.t1), hi1 = domain_hi(v, f.t1);
      double best = (evaluate(v, f.param(s[0], s[1], v)) - q).norm();
      // Gauss-Newton on |S(s) - q|^2 over the face, clamped to its domain.
      for (int it = 0; it < 8; ++it) {
        Eigen::Matrix3d J;
        const Vec3 x = evaluate_jacobian(v, f.param(s[0], s[1], v), J);
        Eigen::Matrix<double, 3, 2> T;
        T.col(0) = J.col(f.t0);
        T.col(1) = J.col(f.t1);
        const Eigen::Matrix2d N = T.transpose() * T;
        if (std::abs(N.determinant()) < 1e-300) break;
        const Eigen::Vector2d step = N.ldlt().solve(T.transpose() * (q - x));
        Eigen::Vector2d sn = s + step;
        sn[0] = std::clamp(sn[0], lo0, hi0);
        sn[1] = std::clamp(sn[1], lo1, hi1);
        const double dn = (evaluate(v, f.param(sn[0], sn[1], v)) - q).norm();
        if (!(dn < best)) break;
        best = dn;
        s = sn;
        if (step.norm() < 1e-12) break;
      }
      d2[size_t(si)] = best;
      d2_patch[size_t(si)] = f.patch;
    });
  }
  double mx2 = 0;
  for (int i = 0; i < ns && nt > 0; ++i) {
    const int p = d2_patch[size_t(i)];
    out.patch_max[size_t(p)] = std::max(out.patch_max[size_t(p)], d2[size_t(i)]);
    psum[size_t(p)] += d2[size_t(i)] * d2[size_t(i)];
    ++pcnt[size_t(p)];
    sum += d2[size_t(i)] * d2[size_t(i)];
    mx2 = std::max(mx2, d2[size_t(i)]);
    ++cnt;
  }
  out.surface_to_patch_max = mx2;
  out.max_abs = std::max(mx, mx2);
  out.rms_abs = cnt ? std::sqrt(sum / double(cnt)) : 0;
  for (int p = 0; p < np; ++p)
    if (pcnt[size_t(p)] > 0) out.patch_rms[size_t(p)] = std::sqrt(psum[size_t(p)] / double(pcnt[size_t(p)]));
  return out;
}

}  // namespace hexsweep
