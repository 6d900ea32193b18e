#include "sweep/automatic_candidates.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <utility>

#include "field/constraints.h"
#include "field/crease_faces.h"
#include "field/extremities.h"
#include "field/selectors.h"
#include "mesh/triangle_adjacency.h"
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
std::vector<AutomaticCandidate> extremity_candidates(const Extremities& e,
                                                     const HexmeshPipelineConfig& config) {
  std::vector<AutomaticCandidate> out;
  const size_t n = e.tips.size();
  for (size_t i = 0; i < n && int(i) < config.automatic_extremity_mins; ++i) {
    AutomaticCandidate c{config.sweep, "", AutomaticCandidate::Kind::extremities};
    c.sweep.min = {geodesic_selector(e.tips[i].tip, e.tips[i].radius)};
    c.sweep.max.clear();
    for (size_t j = 0; j < n; ++j)
      if (j != i) c.sweep.max.push_back(geodesic_selector(e.tips[j].tip, e.tips[j].radius));
    std::ostringstream l;
    l << "extremities: min on " << i + 1 << " of " << n << " " << point_text(e.tips[i].tip)
      << ", max on the other " << n - 1;
    c.label = l.str();
    out.push_back(c);
  }
  return out;
}

// A point strictly inside the face: the centroid of its triangle nearest to
// the face's area-weighted centroid (so nearest_triangle finds that triangle
// again and the selector reproduces the face).
Vec3 point_inside(const SurfaceMesh& s, const std::vector<int>& face) {
  Vec3 centre = Vec3::Zero();
  double total = 0;
  auto centroid = [&](int f) {
    return Vec3((s.V.row(s.F(f, 0)) + s.V.row(s.F(f, 1)) + s.V.row(s.F(f, 2))).transpose() / 3.0);
  };
  for (int f : face) {
    const double a = triangle_area(s, f);
    centre += a * centroid(f);
    total += a;
  }
  if (total > 0) centre /= total;
  int best = face.front();
  for (int f : face)
    if ((centroid(f) - centre).squaredNorm() < (centroid(best) - centre).squaredNorm()) best = f;
  return centroid(best);
}

// Crease-bounded end faces at the two ends of the input surface's geodesic
// diameter (a beam's or a CAD part's end faces). At each end vertex, the
// crease faces around it (three at a box corner) of at most
// config.automatic_face_area x the surface area are ranked by how far their
// vertices lie from the other end on average (a beam's end face before its
// long sides); the first two at each end are paired (at most four
// candidates, disjoint pairs only), since on a squat part the face the sweep
// should end on and a side wall can be alike by any such measure (CGAL's u
// block: its arm's bottom and outer wall) and the hex meshes tell them
// apart. A smooth surface has no crease there (its "face" is everything):
// no candidate.
std::vector<AutomaticCandidate> end_face_candidates(const SurfaceMesh& surface,
                                                    const HexmeshPipelineConfig& config) {
  const int nv = int(surface.V.rows()), nf = int(surface.F.rows());
  if (nv == 0 || nf == 0) return {};
  auto farthest = [&](const std::vector<double>& d, int from) {
    int best = from;
    for (int v = 0; v < nv; ++v)
      if (std::isfinite(d[size_t(v)]) && d[size_t(v)] > d[size_t(best)]) best = v;
    return best;
  };
  const int a = farthest(surface_edge_distances(surface, {surface.F(0, 0)}), surface.F(0, 0));
  const std::vector<double> from_a = surface_edge_distances(surface, {a});
  const int b = farthest(from_a, a);
  if (a == b) return {};
  const std::vector<double> from_b = surface_edge_distances(surface, {b});
  const double angle = config.hex.feature_angle > 0 ? config.hex.feature_angle : 45.0;
  const double total = surface_area(surface);
  auto end_faces = [&](int vertex, const std::vector<double>& from_other) {
    std::vector<std::pair<double, std::vector<int>>> ranked;
    for (std::vector<int>& face : crease_faces_at(surface, vertex, angle)) {
      if (triangles_area(surface, face) > config.automatic_face_area * total) continue;
      double sum = 0;
      int count = 0;
      for (int f : face)
        for (int k = 0; k < 3; ++k)
          if (std::isfinite(from_other[size_t(surface.F(f, k))]))
            sum += from_other[size_t(surface.F(f, k))], ++count;
      ranked.push_back({count > 0 ? sum / count : -1.0, std::move(face)});
    }
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& x, const auto& y) { return x.first > y.first; });
    if (ranked.size() > 2) ranked.resize(2);
    return ranked;
  };
  const auto fa = end_faces(a, from_b), fb = end_faces(b, from_a);
  std::vector<AutomaticCandidate> out;
  for (size_t i = 0; i < fa.size(); ++i)
    for (size_t j = 0; j < fb.size(); ++j) {
      std::vector<int> common;
      std::set_intersection(fa[i].second.begin(), fa[i].second.end(), fb[j].second.begin(),
                            fb[j].second.end(), std::back_inserter(common));
      if (!common.empty()) continue;
      AutomaticCandidate c{config.sweep, "", AutomaticCandidate::Kind::end_faces};
      const Vec3 pa = point_inside(surface, fa[i].second), pb = point_inside(surface, fb[j].second);
      c.sweep.min = {face_selector(pa, angle)};
      c.sweep.max = {face_selector(pb, angle)};
      std::ostringstream l;
      l << "end faces (creases over " << angle << " deg) through " << point_text(pa) << " and "
        << point_text(pb);
      c.label = l.str();
      out.push_back(std::move(c));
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
                                                     const HexmeshPipelineConfig& config,
                                                     Extremities* found) {
  std::vector<AutomaticCandidate> candidates;
  // More than two extremities: the end-region and slab designs leave the
  // other protrusions as dead-end bulges (holes in the slices, missed
  // volume), so the extremity designs go before them (after the end faces).
  // Two: the end regions are that design already.
  Extremities e;
  if (config.automatic_extremities) e = find_extremities(surface, config.extremity_options);
  if (found) *found = e;
  // Crease-bounded end faces first: the design a CAD part with flat end
  // faces wants (a cap on each face), and the cheapest. The search stops at
  // the first good enough candidate, which must fill the shape, so a part
  // whose other protrusions these leave out still goes on to the extremity
  // designs; the other way round, the extremity designs (regions around
  // corner vertices, level sets crowded at those tiny sources, fine meshes)
  // spent CGAL's u.off time limit before its end faces were tried. They come
  // before the geodesic end regions, which cut across such faces and their
  // creases.
  if (config.automatic_faces) candidates = end_face_candidates(surface, config);
  if (e.tips.size() > 2)
    for (AutomaticCandidate& x : extremity_candidates(e, config)) candidates.push_back(std::move(x));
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

namespace {
double missed(const HexStageResult& h) { return std::max(h.fidelity.volume_error, h.fidelity.input_to_hex); }
// Rule 1 of candidate_rank: at most limits.gross_miss of the shape missing.
bool within_gross_miss(const HexStageResult& h, const RankLimits& limits) {
  return !(missed(h) > limits.gross_miss);
}
}  // namespace

CandidateRank candidate_rank(const HexStageResult& h, const RankLimits& limits) {
  const bool fills = fills_shape(h.fidelity, limits.fidelity);
  const double miss = missed(h);
  const int blocks = int(h.base_complex.blocks.size());
  return std::make_tuple(within_gross_miss(h, limits), -h.quality.inverted, -int(h.folded_inside.size()),
                         fills, fills ? 0.0 : -miss, fills ? -blocks : 0, h.quality.min);
}

std::string candidate_figures(const HexStageResult& h) {
  std::ostringstream s;
  s << h.quality.inverted << " inverted";
  if (!h.folded_inside.empty()) s << ", " << h.folded_inside.size() << " folded inside";
  s << ", min SJ " << h.quality.min << ", mean SJ " << h.quality.mean << ", volume error "
    << 100 * h.fidelity.volume_error << "%, input->hex " << 100 * h.fidelity.input_to_hex << "%, "
    << h.base_complex.blocks.size() << " blocks";
  return s.str();
}

std::string why_better(const HexStageResult& a, const HexStageResult& b, const RankLimits& limits) {
  std::ostringstream s;
  const double limit = limits.fidelity;
  const bool fa = fills_shape(a.fidelity, limit), fb = fills_shape(b.fidelity, limit);
  if (within_gross_miss(a, limits) != within_gross_miss(b, limits))
    s << "the other misses more than " << 100 * limits.gross_miss
      << "% of the shape (volume error, input->hex " << 100 * b.fidelity.volume_error << "%, "
      << 100 * b.fidelity.input_to_hex << "% against " << 100 * a.fidelity.volume_error << "%, "
      << 100 * a.fidelity.input_to_hex << "%)";
  else if (a.quality.inverted != b.quality.inverted)
    s << "fewer inverted hexes (" << a.quality.inverted << " against " << b.quality.inverted << ")";
  else if (a.folded_inside.size() != b.folded_inside.size())
    s << "fewer hexes folded inside (" << a.folded_inside.size() << " against " << b.folded_inside.size()
      << "; a patch through one cannot be certified)";
  else if (fa != fb)
    s << "it fills the shape (volume error and input->hex distance within " << 100 * limit
      << "%), the other does not";
  else if (!fa)
    s << "it misses less of the shape (volume error, input->hex distance " << 100 * a.fidelity.volume_error
      << "%, " << 100 * a.fidelity.input_to_hex << "% against " << 100 * b.fidelity.volume_error << "%, "
      << 100 * b.fidelity.input_to_hex << "%)";
  else if (a.base_complex.blocks.size() != b.base_complex.blocks.size())
    s << "fewer blocks (" << a.base_complex.blocks.size() << " against " << b.base_complex.blocks.size()
      << ")";
  else
    s << "a higher minimum scaled Jacobian (" << a.quality.min << " against " << b.quality.min << ")";
  return s.str();
}

}  // namespace hexsweep
