// `hexsweep check FILE.(xml|mfem|txt|h5) [--json OUT]`: reads a multipatch spline
// volume made by any tool (G+Smo, MFEM, GeoPDEs, hexsweep), reports per patch
// degrees, knot spans and control-point counts, certifies det J > 0 with the
// Bernstein bound (lib/spline certify_jacobian), samples det J and the scaled
// Jacobian, and measures every interface (both sides evaluated with the
// written orientation). Files without topology get it derived from corner
// coincidence, reported as such. Exit 5 (quality_failure) when a patch is not
// certified (negative or undecided); the report is printed first.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.h"
#include "iga_export/multipatch_io.h"
#include "iga_export/patch_topology.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"
#include "spline/certify_jacobian.h"
#include "spline/spline_eval.h"

namespace hexsweep::cli {
namespace {

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int spans(const KnotVector& kv) {
  int n = 0;
  for (int i = kv.degree; i < kv.size(); ++i) n += kv.knots[size_t(i + 1)] > kv.knots[size_t(i)];
  return n;
}

// det J on a uniform (n+1)^3 grid of normalized parameters: min and max.
void sample_det(const SplineVolume& v, int n, double& lo, double& hi) {
  lo = 1e300, hi = -1e300;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Eigen::Matrix3d J;
        evaluate_jacobian(v, domain_point(v, Vec3(i, j, k) / n), J);
        const double d = J.determinant();
        lo = std::min(lo, d), hi = std::max(hi, d);
      }
}

// The same volume with u reversed: det J changes sign, so certifying it proves
// det J < 0 everywhere on the original (a left-handed, not a tangled, patch).
SplineVolume reverse_u(const SplineVolume& v) {
  SplineVolume r = v;
  KnotVector& kv = r.basis[0];
  const double a = kv.knots.front(), b = kv.knots.back();
  for (size_t i = 0; i < kv.knots.size(); ++i) kv.knots[i] = a + b - v.basis[0].knots[kv.knots.size() - 1 - i];
  const int nu = v.count(0);
  for (int k = 0; k < v.count(2); ++k)
    for (int j = 0; j < v.count(1); ++j)
      for (int i = 0; i < nu; ++i) {
        r.control_points.row(v.index(i, j, k)) = v.control_points.row(v.index(nu - 1 - i, j, k));
        if (v.rational()) r.weights[v.index(i, j, k)] = v.weights[v.index(nu - 1 - i, j, k)];
      }
  return r;
}

}  // namespace

void check_spline_file(const std::string& path, const std::string& json_out) {
  const auto t0 = std::chrono::steady_clock::now();
  Multipatch mp = read_multipatch(path);
  const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bool derived = false, no_topology = false;
  if (mp.interfaces.empty() && mp.boundary.empty()) {
    // No topology in the file (e.g. a G+Smo Geometry list): derive it from coinciding corners.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& v : mp.patches) {
      lo = lo.cwiseMin(v.control_points.colwise().minCoeff().transpose());
      hi = hi.cwiseMax(v.control_points.colwise().maxCoeff().transpose());
    }
    const auto ids = iga::corner_ids_from_geometry(mp, 1e-9 * (hi - lo).norm());
    derived = iga::topology_from_corner_ids(ids, mp.interfaces, mp.boundary);
    no_topology = !derived;
  }

  nlohmann::json j;
  j["file"] = path;
  j["patches"] = mp.patches.size();
  j["topology"] = derived ? "derived from corner coincidence" : "from file";
  std::ostringstream out;
  out << "file: " << path << "\n";
  out << "patches: " << mp.patches.size() << ", interfaces: " << mp.interfaces.size()
      << ", boundary faces: " << mp.boundary.size() << (derived ? " (topology derived from coinciding corners)" : "")
      << (no_topology ? " (none in the file; the corners do not form a conforming multipatch)" : "")
      << "\n";
  int certified = 0, negative = 0, undecided = 0, left = 0;
  double min_bound = 1e300;
  const auto t1 = std::chrono::steady_clock::now();
  j["patch"] = nlohmann::json::array();
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const SplineVolume& v = mp.patches[p];
    const JacobianCertificate cert = certify_jacobian(v);
    // A patch with det J < 0 everywhere is left-handed (G+Smo: fixOrientation), not tangled.
    const bool left_handed = cert.status == "negative" && certify_jacobian(reverse_u(v)).status == "certified";
    left += left_handed;
    double sj_min = 0, sj_mean = 0;
    scaled_jacobian_gauss(v, sj_min, sj_mean);
    double det_lo, det_hi;
    sample_det(v, 8, det_lo, det_hi);
    certified += cert.status == "certified";
    negative += cert.status == "negative";
    undecided += cert.status != "certified" && cert.status != "negative";
    min_bound = std::min(min_bound, cert.min_det_bound);
    nlohmann::json jp;
    jp["index"] = p;
    jp["degrees"] = {v.basis[0].degree, v.basis[1].degree, v.basis[2].degree};
    jp["control_points"] = {v.count(0), v.count(1), v.count(2)};
    jp["knot_spans"] = {spans(v.basis[0]), spans(v.basis[1]), spans(v.basis[2])};
    jp["rational"] = v.rational();
    jp["status"] = cert.status;
    jp["left_handed"] = left_handed;
    jp["min_det_bound"] = cert.min_det_bound;
    jp["bezier_elements"] = cert.elements;
    jp["subdivided_elements"] = cert.subdivided_elements;
    jp["det_sampled_min"] = det_lo;
    jp["det_sampled_max"] = det_hi;
    jp["scaled_jacobian_gauss_min"] = sj_min;
    jp["scaled_jacobian_gauss_mean"] = sj_mean;
    if (cert.status == "negative") jp["negative_point"] = {cert.negative_point[0], cert.negative_point[1], cert.negative_point[2]};
    j["patch"].push_back(jp);
    out << "patch " << p << ": degrees " << v.basis[0].degree << " " << v.basis[1].degree << " " << v.basis[2].degree
        << ", control points " << v.count(0) << "x" << v.count(1) << "x" << v.count(2) << ", knot spans "
        << spans(v.basis[0]) << "x" << spans(v.basis[1]) << "x" << spans(v.basis[2]) << (v.rational() ? ", NURBS" : "")
        << "; det J " << cert.status << (left_handed ? " (left-handed: det J < 0 proved everywhere)" : "") << " (lower bound " << num(cert.min_det_bound) << "; sampled "
        << num(det_lo) << " .. " << num(det_hi) << "); scaled Jacobian at Gauss points min " << num(sj_min)
        << " mean " << num(sj_mean) << "\n";
  }
  const double certify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  double worst_gap = 0;
  j["interfaces"] = nlohmann::json::array();
  for (const PatchInterface& f : mp.interfaces) {
    const double gap = iga::interface_mismatch(mp, f, 9);
    worst_gap = std::max(worst_gap, gap);
    j["interfaces"].push_back({{"patch_a", f.patch_a}, {"side_a", f.side_a}, {"patch_b", f.patch_b},
                               {"side_b", f.side_b}, {"gap", gap}});
  }
  j["boundary"] = nlohmann::json::array();
  for (const PatchBoundary& b : mp.boundary) j["boundary"].push_back({{"patch", b.patch}, {"side", b.side}});
  j["summary"] = {{"certified", certified}, {"negative", negative}, {"undecided", undecided}, {"left_handed", left},
                  {"min_det_bound", min_bound}, {"interface_gap_max", worst_gap},
                  {"seconds_read", read_seconds}, {"seconds_certify", certify_seconds}};
  out << "det J > 0 proved (Bernstein bound) for " << certified << " of " << mp.patches.size() << " patches";
  if (negative) out << ", " << negative << " with det J <= 0";
  if (left) out << " (" << left << " of them left-handed: det J < 0 everywhere, reversed orientation, not tangled)";
  if (undecided) out << ", " << undecided << " undecided";
  out << "; interface gap max " << num(worst_gap) << " over " << mp.interfaces.size() << " interfaces\n";
  out << "time: read " << num(read_seconds) << " s, certify " << num(certify_seconds) << " s\n";
  std::cout << out.str() << std::flush;
  if (!json_out.empty()) write_file_atomically(json_out, [&](std::ostream& os) { os << j.dump(2) << "\n"; });
  if (negative + undecided > 0)
    throw QualityError(path + ": " + std::to_string(negative + undecided) + " patch(es) without a det J > 0 certificate");
}

}  // namespace hexsweep::cli
