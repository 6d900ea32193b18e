// `hexsweep check FILE.(xml|mfem|txt|h5) [--json OUT] [--html PAGE] [-s SURFACE]`: reads a multipatch spline
// volume made by any tool (G+Smo, MFEM, GeoPDEs, hexsweep), reports per patch
// degrees, knot spans and control-point counts, certifies det J > 0 with the
// Bernstein bound (lib/spline certify_jacobian), samples det J and the scaled
// Jacobian, and measures every interface (both sides evaluated with the
// written orientation). Files without topology get it derived from corner
// coincidence, reported as such. With -s the outer faces are measured against a
// surface (two-sided deviation). --html writes the report page shared with
// `run` (lib/report: per-patch table with the worst point, interfaces, 3D view).
// Exit 5 (quality_failure) when a patch is not certified (negative or
// undecided); the report is printed and written first.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "check_page.h"
#include "commands.h"
#include "iga_export/multipatch_io.h"
#include "iga_export/patch_topology.h"
#include "io/read_surface.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"
#include "report/report_html.h"
#include "report/report_spline.h"
#include "report/run_report.h"
#include "spline/certify_jacobian.h"
#include "spline/spline_eval.h"
#include "spline/surface_deviation.h"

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
  for (size_t i = 0; i < kv.knots.size(); ++i)
    kv.knots[i] = a + b - v.basis[0].knots[kv.knots.size() - 1 - i];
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

namespace {
double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string format_name(const std::string& path) {
  std::string ext =
      path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".xml") return "G+Smo XML";
  if (ext == ".mfem") return "MFEM NURBS mesh";
  if (ext == ".txt") return "GeoPDEs multipatch";
  if (ext == ".h5") return "hexsweep HDF5";
  return "spline file";
}
}  // namespace

void check_spline_file(const std::string& path, const CheckOutputs& outputs) {
  const std::string& json_out = outputs.json;
  const auto t_start = std::chrono::steady_clock::now();
  const auto t0 = t_start;
  // Read the surface first: a bad -s fails before the certification work.
  SurfaceMesh surface;
  if (!outputs.surface.empty()) surface = read_surface(outputs.surface);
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
      << ", boundary faces: " << mp.boundary.size()
      << (derived ? " (topology derived from coinciding corners)" : "")
      << (no_topology ? " (none in the file; the corners do not form a conforming multipatch)" : "") << "\n";
  int certified = 0, negative = 0, undecided = 0, left = 0;
  double min_bound = 1e300;
  const auto t1 = std::chrono::steady_clock::now();
  j["patch"] = nlohmann::json::array();
  PatchesReport pr;
  pr.count = int(mp.patches.size());
  double sj_all_min = 1e300, sj_weighted = 0, sj_weight = 0;
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const SplineVolume& v = mp.patches[p];
    const JacobianCertificate cert = certify_jacobian(v);
    // A patch with det J < 0 everywhere is left-handed (G+Smo: fixOrientation), not tangled.
    const bool left_handed =
        cert.status == "negative" && certify_jacobian(reverse_u(v)).status == "certified";
    left += left_handed;
    double sj_min = 0, sj_mean = 0;
    scaled_jacobian_gauss(v, sj_min, sj_mean);
    double det_lo, det_hi;
    sample_det(v, 8, det_lo, det_hi);
    PatchEntry e;
    e.id = int(p);
    e.status = cert.status;
    e.min_det_bound = cert.min_det_bound;
    e.scaled_min = sj_min;
    e.scaled_mean = sj_mean;
    e.remedy =
        left_handed ? "reverse one parameter direction (left-handed patch; G+Smo: fixOrientation)" : "none";
    for (int d = 0; d < 3; ++d) e.degree[size_t(d)] = v.basis[size_t(d)].degree;
    pr.degree = std::max({pr.degree, e.degree[0], e.degree[1], e.degree[2]});
    if (cert.status == "negative") {
      Eigen::Matrix3d J;
      evaluate_jacobian(v, cert.negative_point, J);
      e.worst_point = worst_point_at(v, cert.negative_point, J.determinant(), "det J <= 0 (witness)");
    } else {
      e.worst_point = min_det_point(v, 8);
    }
    pr.per_patch.push_back(e);
    sj_all_min = std::min(sj_all_min, sj_min);
    sj_weighted += sj_mean * std::max(1, cert.elements);
    sj_weight += std::max(1, cert.elements);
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
    if (cert.status == "negative")
      jp["negative_point"] = {cert.negative_point[0], cert.negative_point[1], cert.negative_point[2]};
    j["patch"].push_back(jp);
    out << "patch " << p << ": degrees " << v.basis[0].degree << " " << v.basis[1].degree << " "
        << v.basis[2].degree << ", control points " << v.count(0) << "x" << v.count(1) << "x" << v.count(2)
        << ", knot spans " << spans(v.basis[0]) << "x" << spans(v.basis[1]) << "x" << spans(v.basis[2])
        << (v.rational() ? ", NURBS" : "") << "; det J " << cert.status
        << (left_handed ? " (left-handed: det J < 0 proved everywhere)" : "") << " (lower bound "
        << num(cert.min_det_bound) << "; sampled " << num(det_lo) << " .. " << num(det_hi)
        << "); scaled Jacobian at Gauss points min " << num(sj_min) << " mean " << num(sj_mean) << "\n";
  }
  const double certify_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  double worst_gap = 0;
  const auto t2 = std::chrono::steady_clock::now();
  j["interfaces"] = nlohmann::json::array();
  for (const PatchInterface& f : mp.interfaces) {
    const double gap = iga::interface_mismatch(mp, f, 9);
    worst_gap = std::max(worst_gap, gap);
    pr.interfaces.push_back({f.patch_a, f.side_a, f.patch_b, f.side_b, gap});
    j["interfaces"].push_back({{"patch_a", f.patch_a},
                               {"side_a", f.side_a},
                               {"patch_b", f.patch_b},
                               {"side_b", f.side_b},
                               {"gap", gap}});
  }
  const double interface_seconds = since(t2);
  double deviation_seconds = 0;
  if (!outputs.surface.empty() && !mp.patches.empty()) {
    const auto t3 = std::chrono::steady_clock::now();
    // Without topology every side counts as outer (the page says so in its warnings).
    Multipatch all_sides;
    const Multipatch* measured = &mp;
    if (mp.boundary.empty()) {
      all_sides = mp;
      for (int p = 0; p < int(mp.patches.size()); ++p)
        for (int s = 0; s < 6; ++s) all_sides.boundary.push_back({p, s});
      measured = &all_sides;
    }
    const DeviationResult dev = surface_deviation(*measured, surface);
    deviation_seconds = since(t3);
    const double diag = dev.diagonal > 0 ? dev.diagonal : 1.0;
    pr.surface_deviation = SurfaceDeviationReport{dev.max_abs / diag, dev.rms_abs / diag};
    for (size_t p = 0; p < pr.per_patch.size() && p < dev.patch_max.size(); ++p)
      if (dev.patch_max[p] >= 0) {
        pr.per_patch[p].deviation_max_rel = dev.patch_max[p] / diag;
        pr.per_patch[p].deviation_rms_rel = dev.patch_rms[p] / diag;
      }
    j["surface_deviation"] = {{"surface", outputs.surface},
                              {"max_rel", dev.max_abs / diag},
                              {"rms_rel", dev.rms_abs / diag},
                              {"patch_to_surface_max", dev.patch_to_surface_max},
                              {"surface_to_patch_max", dev.surface_to_patch_max},
                              {"diagonal", dev.diagonal}};
    out << "surface deviation against " << outputs.surface << ": max " << num(100 * dev.max_abs / diag)
        << "% rms " << num(100 * dev.rms_abs / diag) << "% of the surface's bounding-box diagonal\n";
  }
  j["boundary"] = nlohmann::json::array();
  for (const PatchBoundary& b : mp.boundary) j["boundary"].push_back({{"patch", b.patch}, {"side", b.side}});
  j["summary"] = {{"certified", certified},       {"negative", negative},
                  {"undecided", undecided},       {"left_handed", left},
                  {"min_det_bound", min_bound},   {"interface_gap_max", worst_gap},
                  {"seconds_read", read_seconds}, {"seconds_certify", certify_seconds}};
  out << "det J > 0 proved (Bernstein bound) for " << certified << " of " << mp.patches.size() << " patches";
  if (negative) out << ", " << negative << " with det J <= 0";
  if (left)
    out << " (" << left << " of them left-handed: det J < 0 everywhere, reversed orientation, not tangled)";
  if (undecided) out << ", " << undecided << " undecided";
  out << "; interface gap max " << num(worst_gap) << " over " << mp.interfaces.size() << " interfaces\n";
  out << "time: read " << num(read_seconds) << " s, certify " << num(certify_seconds) << " s\n";
  std::cout << out.str() << std::flush;
  if (!json_out.empty()) write_file_atomically(json_out, [&](std::ostream& os) { os << j.dump(2) << "\n"; });
  if (!outputs.html.empty()) {
    const auto t4 = std::chrono::steady_clock::now();
    pr.jacobian.certified_positive = !mp.patches.empty() && certified == int(mp.patches.size());
    pr.jacobian.min_det_bound = mp.patches.empty() ? 0 : min_bound;
    pr.jacobian.scaled_min = mp.patches.empty() ? 0 : sj_all_min;
    pr.jacobian.scaled_mean = sj_weight > 0 ? sj_weighted / sj_weight : 0;
    pr.interface_gap_max = mp.interfaces.empty() ? std::optional<double>() : std::optional<double>(worst_gap);
    RunReport rep;
    rep.command = "check";
    rep.checked_file = path;
    rep.checked_format = format_name(path);
    rep.tool_version = HEXSWEEP_VERSION;
    rep.command_line = outputs.command_line;
    rep.patches = pr;
    if (derived)
      rep.warnings.push_back(
          "the file has no topology: interfaces and boundary derived from coinciding corners");
    if (no_topology)
      rep.warnings.push_back(
          "the file has no topology and its corners do not form a conforming multipatch: "
          "every patch side is drawn and measured as outer");
    if (left > 0)
      rep.warnings.push_back(
          std::to_string(left) +
          " patch(es) left-handed: det J < 0 everywhere (reversed orientation, not tangled)");
    rep.timings_s = {{"read", read_seconds}, {"certify", certify_seconds}, {"interfaces", interface_seconds}};
    if (!outputs.surface.empty()) rep.timings_s.push_back({"deviation", deviation_seconds});
    const ReportPictures pictures = report_pictures_from_multipatch(mp);
    rep.timings_s.push_back({"report", since(t4)});
    write_check_page(outputs.html, rep, pictures, t_start, t4);
  }
  if (negative + undecided > 0)
    throw QualityError(path + ": " + std::to_string(negative + undecided) +
                       " patch(es) without a det J > 0 certificate");
}

}  // namespace hexsweep::cli
