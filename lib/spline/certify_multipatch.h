#pragma once
// Certification and measurement of a whole multipatch (for `hexsweep fit`,
// `hexsweep check` and `hexsweep run`): det J proof per patch, scaled Jacobian at
// Gauss points, interface gap, and two-sided surface deviation.
#include <vector>

#include "spline/certify_jacobian.h"
#include "spline/multipatch.h"

namespace hexsweep {

struct CertifySummary {
  int certified = 0, negative = 0, undecided = 0;
  double min_det_bound = 0;
  double scaled_jacobian_min = 0, scaled_jacobian_mean = 0;
  double interface_gap = 0;        // absolute, max over interfaces
  double diagonal = 0;             // bounding-box diagonal of all control points
  double deviation_max_rel = -1, deviation_rms_rel = -1;  // -1: no surface given
  double seconds_certify = 0, seconds_measure = 0;
};

// Fills multipatch.quality (one per patch; keeps an existing `remedy`).
// `surface` may be null (deviation fields stay -1). Throws ConfigError for an
// inconsistent volume (bad knots or counts).
void certify_multipatch(Multipatch& multipatch, const SurfaceMesh* surface, const CertifyConfig& config = {},
                        CertifySummary* summary = nullptr, int deviation_samples = 8);

// The measuring half of certify_multipatch for certificates computed already
// (one per patch): quality fields, scaled Jacobian, interface gap, deviation.
void measure_multipatch(Multipatch& multipatch, const std::vector<JacobianCertificate>& certificates,
                        const SurfaceMesh* surface, CertifySummary* summary = nullptr, int deviation_samples = 8);

// Max distance between the two sides of every interface, sampled on a grid of
// `samples` points per element edge plus the knots (absolute length).
double interface_gap(const Multipatch& multipatch, int samples = 4);

}  // namespace hexsweep
