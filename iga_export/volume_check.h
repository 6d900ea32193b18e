#pragma once
// Structural checks every reader runs before handing a multipatch on, and every
// writer runs before writing: bad data stops with one clear message instead of
// producing a file no solver can load (or crashing an evaluator later).
#include <string>

#include "spline/multipatch.h"

namespace hexsweep::iga {

// Limits that keep a hostile file from making us allocate without bound.
constexpr int max_degree = 30;
constexpr long long max_control_points = 50'000'000;  // per patch

// Checks one knot vector: degree in [1, max_degree], finite, non-decreasing,
// clamped (first and last knot repeated degree+1 times), non-empty domain,
// interior multiplicity <= degree, at least degree+1 basis functions.
// Returns an empty string when fine, else the problem.
std::string knot_vector_problem(const KnotVector& kv);

// Checks a whole volume: knot vectors, control-point and weight counts,
// finite coordinates, positive finite weights. Empty string when fine.
std::string volume_problem(const SplineVolume& volume);

// Throws InputError(file, "patch K: ...") on the first problem of any patch, or
// of the topology (patch/side indices, direction maps that are not permutations
// mapping normal to normal, a patch face used by two records, quality count).
void check_multipatch(const std::string& file, const Multipatch& multipatch);

// Same checks for data we are about to write: throws OutputError(file, ...).
void check_multipatch_for_output(const std::string& file, const Multipatch& multipatch);

}  // namespace hexsweep::iga
