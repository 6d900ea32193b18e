#include "sweep/automatic_candidates.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <sstream>
#include <utility>

#include "field/selectors.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep {
namespace {

// Principal axes of the surface (area-weighted triangle centroids), unit,
// largest spread first.
std::array<Vec3, 3> principal_axes(const SurfaceMesh& s) {
  double total = 0;
  Vec3 mean = Vec3::Zero();
  std::vector<std::pair<Vec3, double>> pts;
  for (int f = 0; f < s.F.rows(); ++f) {
    const Vec3 a = s.V.row(s.F(f, 0)), b = s.V.row(s.F(f, 1)), c = s.V.row(s.F(f, 2));
    const double w = 0.5 * (b - a).cross(c - a).norm();
    pts.push_back({(a + b + c) / 3.0, w});
    mean += w * pts.back().first;
    total += w;
  }
  std::array<Vec3, 3> out{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  if (!(total > 0)) return out;
  mean /= total;
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (const auto& [p, w] : pts) C += w * (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
  for (int k = 0; k < 3; ++k) out[size_t(k)] = eig.eigenvectors().col(2 - k).normalized();
  return out;
}

}  // namespace

std::vector<AutomaticCandidate> automatic_candidates(const SurfaceMesh& surface,
                                                     const HexmeshPipelineConfig& config) {
  std::vector<AutomaticCandidate> candidates;
  for (double radius : config.automatic_radii) {
    AutomaticCandidate c{config.sweep, ""};
    c.sweep.automatic_radius = radius;
    std::ostringstream l;
    l << "end regions " << 100 * radius << "%";
    c.label = l.str();
    candidates.push_back(c);
  }
  if (!config.automatic_axes) return candidates;
  const std::array<Vec3, 3> axes = principal_axes(surface);
  for (int k = 0; k < 3; ++k) {
    const Vec3 n = axes[size_t(k)];
    double lo = 1e300, hi = -1e300;
    for (int v = 0; v < surface.V.rows(); ++v) {
      const double p = n.dot(surface.V.row(v).transpose());
      lo = std::min(lo, p);
      hi = std::max(hi, p);
    }
    const double slab = config.automatic_slab * (hi - lo);
    AutomaticCandidate c{config.sweep, ""};
    c.sweep.min = {halfspace_selector(n, lo + slab)};
    c.sweep.max = {halfspace_selector(-n, -(hi - slab))};
    std::ostringstream l;
    l << "slabs across principal axis " << k + 1 << " (" << n.x() << ", " << n.y() << ", " << n.z() << ")";
    c.label = l.str();
    candidates.push_back(c);
  }
  return candidates;
}

std::tuple<int, bool, double> candidate_rank(const HexStageResult& h, double limit) {
  const bool fills = fills_shape(h.fidelity, limit);
  const double miss = std::max(h.fidelity.volume_error, h.fidelity.input_to_hex);
  return std::make_tuple(-h.quality.inverted, fills, fills ? h.quality.min : -miss);
}

std::string candidate_figures(const HexStageResult& h) {
  std::ostringstream s;
  s << h.quality.inverted << " inverted, min SJ " << h.quality.min << ", mean SJ " << h.quality.mean
    << ", volume error " << 100 * h.fidelity.volume_error << "%";
  return s.str();
}

std::string why_better(const HexStageResult& a, const HexStageResult& b, double limit) {
  std::ostringstream s;
  const bool fa = fills_shape(a.fidelity, limit), fb = fills_shape(b.fidelity, limit);
  if (a.quality.inverted != b.quality.inverted)
    s << "fewer inverted hexes (" << a.quality.inverted << " against " << b.quality.inverted << ")";
  else if (fa != fb)
    s << "it fills the shape (volume error and input->hex distance within " << 100 * limit
      << "%), the other does not";
  else if (fa)
    s << "a higher minimum scaled Jacobian (" << a.quality.min << " against " << b.quality.min << ")";
  else
    s << "it misses less of the shape (volume error " << 100 * a.fidelity.volume_error << "% against "
      << 100 * b.fidelity.volume_error << "%)";
  return s.str();
}

}  // namespace hexsweep
