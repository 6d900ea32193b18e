#include "spline/certify_multipatch.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "mesh/error.h"
#include "spline/knot_vector.h"
#include "spline/spline_eval.h"
#include "spline/surface_deviation.h"

namespace hexsweep {
namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

double interface_gap(const Multipatch& mp, int samples) {
  std::vector<double> gap(mp.interfaces.size(), 0.0);
  tbb::parallel_for(size_t(0), mp.interfaces.size(), [&](size_t f) {
    const PatchInterface& pi = mp.interfaces[f];
    const SplineVolume& A = mp.patches[size_t(pi.patch_a)];
    const SplineVolume& B = mp.patches[size_t(pi.patch_b)];
    const int da = pi.side_a / 2, db = pi.side_b / 2;
    const int t0 = da == 0 ? 1 : 0, t1 = da == 2 ? 1 : 2;
    const std::vector<double> s0 = element_samples(A.basis[size_t(t0)], samples),
                              s1 = element_samples(A.basis[size_t(t1)], samples);
    double g = 0;
    for (double y : s1)
      for (double x : s0) {
        Vec3 ua, ub;
        ua[da] = side_is_max(pi.side_a) ? domain_hi(A, da) : domain_lo(A, da);
        ua[t0] = x;
        ua[t1] = y;
        ub[db] = side_is_max(pi.side_b) ? domain_hi(B, db) : domain_lo(B, db);
        for (int d : {t0, t1}) {
          const int e = pi.direction_map[size_t(d)];
          const double r = (ua[d] - domain_lo(A, d)) / (domain_hi(A, d) - domain_lo(A, d));
          const double rr = pi.direction_same[size_t(d)] ? r : 1.0 - r;
          ub[e] = domain_lo(B, e) + rr * (domain_hi(B, e) - domain_lo(B, e));
        }
        g = std::max(g, (evaluate(A, ua) - evaluate(B, ub)).norm());
      }
    gap[f] = g;
  });
  return gap.empty() ? 0.0 : *std::max_element(gap.begin(), gap.end());
}

void measure_multipatch(Multipatch& mp, const std::vector<JacobianCertificate>& cert, const SurfaceMesh* surface,
                        CertifySummary* summary, int deviation_samples) {
  const int np = int(mp.patches.size());
  if (int(cert.size()) != np) throw InternalError("measure_multipatch: one certificate per patch expected");
  const auto tm = Clock::now();
  std::vector<std::string> remedy(size_t(np), "none");
  for (int p = 0; p < std::min(np, int(mp.quality.size())); ++p) remedy[size_t(p)] = mp.quality[size_t(p)].remedy;
  mp.quality.assign(size_t(np), PatchQuality{});
  CertifySummary s;
  s.min_det_bound = std::numeric_limits<double>::infinity();
  s.scaled_jacobian_min = std::numeric_limits<double>::infinity();
  double sj_sum = 0;
  std::vector<double> sjmin(static_cast<size_t>(np)), sjmean(static_cast<size_t>(np));
  tbb::parallel_for(0, np, [&](int p) { scaled_jacobian_gauss(mp.patches[size_t(p)], sjmin[size_t(p)], sjmean[size_t(p)]); });
  Eigen::MatrixX3d all(0, 3);
  for (int p = 0; p < np; ++p) {
    PatchQuality& q = mp.quality[size_t(p)];
    const JacobianCertificate& c = cert[size_t(p)];
    q.status = c.status;
    q.min_det_bound = c.min_det_bound;
    q.negative_point = c.negative_point;
    q.remedy = remedy[size_t(p)];
    q.scaled_jacobian_min = sjmin[size_t(p)];
    q.scaled_jacobian_mean = sjmean[size_t(p)];
    q.deviation_max_rel = q.deviation_rms_rel = -1;
    s.certified += c.status == "certified";
    s.negative += c.status == "negative";
    s.undecided += c.status != "certified" && c.status != "negative";
    s.min_det_bound = std::min(s.min_det_bound, c.min_det_bound);
    s.scaled_jacobian_min = std::min(s.scaled_jacobian_min, q.scaled_jacobian_min);
    sj_sum += q.scaled_jacobian_mean;
    Eigen::MatrixX3d tmp(all.rows() + mp.patches[size_t(p)].control_points.rows(), 3);
    tmp << all, mp.patches[size_t(p)].control_points;
    all.swap(tmp);
  }
  s.scaled_jacobian_mean = np ? sj_sum / np : 0;
  s.diagonal = bounding_box_diagonal(all);
  s.interface_gap = interface_gap(mp);
  if (surface && surface->F.rows() > 0 && !mp.boundary.empty()) {
    const DeviationResult dev = surface_deviation(mp, *surface, deviation_samples);
    s.deviation_max_rel = dev.max_abs / dev.diagonal;
    s.deviation_rms_rel = dev.rms_abs / dev.diagonal;
    for (int p = 0; p < np; ++p) {
      if (dev.patch_max[size_t(p)] < 0) continue;
      mp.quality[size_t(p)].deviation_max_rel = dev.patch_max[size_t(p)] / dev.diagonal;
      mp.quality[size_t(p)].deviation_rms_rel = dev.patch_rms[size_t(p)] / dev.diagonal;
    }
  }
  s.seconds_measure = seconds_since(tm);
  if (summary) {
    s.seconds_certify = summary->seconds_certify;
    *summary = s;
  }
}

void certify_multipatch(Multipatch& mp, const SurfaceMesh* surface, const CertifyConfig& config,
                        CertifySummary* summary, int deviation_samples) {
  const int np = int(mp.patches.size());
  for (const SplineVolume& v : mp.patches) check_volume(v);
  for (const PatchInterface& pi : mp.interfaces)
    if (pi.patch_a < 0 || pi.patch_a >= np || pi.patch_b < 0 || pi.patch_b >= np || pi.side_a < 0 ||
        pi.side_a > 5 || pi.side_b < 0 || pi.side_b > 5)
      throw ConfigError("multipatch: interface refers to a missing patch or side");
  for (const PatchBoundary& b : mp.boundary)
    if (b.patch < 0 || b.patch >= np || b.side < 0 || b.side > 5)
      throw ConfigError("multipatch: boundary refers to a missing patch or side");
  const auto tc = Clock::now();
  std::vector<JacobianCertificate> cert(static_cast<size_t>(np));
  tbb::parallel_for(0, np, [&](int p) { cert[size_t(p)] = certify_jacobian(mp.patches[size_t(p)], config); });
  CertifySummary s;
  s.seconds_certify = seconds_since(tc);
  measure_multipatch(mp, cert, surface, &s, deviation_samples);
  if (summary) *summary = s;
}

}  // namespace hexsweep
