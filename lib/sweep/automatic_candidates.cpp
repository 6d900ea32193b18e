#include "sweep/automatic_candidates.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <iomanip>
#include <sstream>
#include <utility>

#include "field/extremities.h"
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

std::string point_text(const Vec3& p) {
  std::ostringstream s;
  s << std::setprecision(4) << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// Min on one extremity, max on all the others, for the first
// config.automatic_extremity_mins extremities as the min.
std::vector<AutomaticCandidate> extremity_candidates(const Extremities& e, const HexmeshPipelineConfig& config) {
  std::vector<AutomaticCandidate> out;
  const size_t n = e.tips.size();
  for (size_t i = 0; i < n && int(i) < config.automatic_extremity_mins; ++i) {
    AutomaticCandidate c{config.sweep, "", AutomaticCandidate::Kind::extremities};
    c.sweep.min = {geodesic_selector(e.tips[i].tip, e.tips[i].radius)};
    c.sweep.max.clear();
    for (size_t j = 0; j < n; ++j)
      if (j != i) c.sweep.max.push_back(geodesic_selector(e.tips[j].tip, e.tips[j].radius));
    std::ostringstream l;
    l << "extremities: min on " << i + 1 << " of " << n << " " << point_text(e.tips[i].tip) << ", max on the other "
      << n - 1;
    c.label = l.str();
    out.push_back(c);
  }
  return out;
}

}  // namespace

std::string describe_extremities(const Extremities& e) {
  std::ostringstream s;
  s << std::setprecision(3) << e.tips.size() << " extremities (" << e.candidates
    << " local maxima of the mean geodesic distance; geodesic diameter " << e.diameter << "):";
  for (size_t i = 0; i < e.tips.size(); ++i)
    s << (i ? "," : "") << " " << i + 1 << " at " << point_text(e.tips[i].tip) << " persistence "
      << e.tips[i].persistence << " region " << e.tips[i].radius;
  return s.str();
}

std::vector<AutomaticCandidate> automatic_candidates(const SurfaceMesh& surface,
                                                     const HexmeshPipelineConfig& config, Extremities* found) {
  std::vector<AutomaticCandidate> candidates;
  // More than two extremities: the end-region and slab designs leave the
  // other protrusions as dead-end bulges (holes in the slices, missed
  // volume), so the extremity designs go first. Two: the end regions are
  // that design already.
  Extremities e;
  if (config.automatic_extremities) e = find_extremities(surface, config.extremity_options);
  if (found) *found = e;
  if (e.tips.size() > 2) candidates = extremity_candidates(e, config);
  for (double radius : config.automatic_radii) {
    AutomaticCandidate c{config.sweep, "", AutomaticCandidate::Kind::end_regions};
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
    AutomaticCandidate c{config.sweep, "", AutomaticCandidate::Kind::slabs};
    c.sweep.min = {halfspace_selector(n, lo + slab)};
    c.sweep.max = {halfspace_selector(-n, -(hi - slab))};
    std::ostringstream l;
    l << "slabs across principal axis " << k + 1 << " (" << n.x() << ", " << n.y() << ", " << n.z() << ")";
    c.label = l.str();
    candidates.push_back(c);
  }
  return candidates;
}

std::tuple<int, bool, double, int, double> candidate_rank(const HexStageResult& h, double limit) {
  const bool fills = fills_shape(h.fidelity, limit);
  const double miss = std::max(h.fidelity.volume_error, h.fidelity.input_to_hex);
  const int blocks = int(h.base_complex.blocks.size());
  return std::make_tuple(-h.quality.inverted, fills, fills ? 0.0 : -miss, fills ? -blocks : 0, h.quality.min);
}

std::string candidate_figures(const HexStageResult& h) {
  std::ostringstream s;
  s << h.quality.inverted << " inverted, min SJ " << h.quality.min << ", mean SJ " << h.quality.mean
    << ", volume error " << 100 * h.fidelity.volume_error << "%, input->hex " << 100 * h.fidelity.input_to_hex
    << "%, " << h.base_complex.blocks.size() << " blocks";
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
  else if (!fa)
    s << "it misses less of the shape (volume error, input->hex distance " << 100 * a.fidelity.volume_error << "%, "
      << 100 * a.fidelity.input_to_hex << "% against " << 100 * b.fidelity.volume_error << "%, "
      << 100 * b.fidelity.input_to_hex << "%)";
  else if (a.base_complex.blocks.size() != b.base_complex.blocks.size())
    s << "fewer blocks (" << a.base_complex.blocks.size() << " against " << b.base_complex.blocks.size() << ")";
  else
    s << "a higher minimum scaled Jacobian (" << a.quality.min << " against " << b.quality.min << ")";
  return s.str();
}

}  // namespace hexsweep
