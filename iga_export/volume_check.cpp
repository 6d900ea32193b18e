#include "iga_export/volume_check.h"

#include <cmath>
#include <set>
#include <utility>

#include "iga_export/text_scan.h"
#include "mesh/error.h"

namespace hexsweep::iga {

std::string knot_vector_problem(const KnotVector& kv) {
  const int p = kv.degree;
  if (p < 1 || p > max_degree)
    return "degree " + std::to_string(p) + " not in [1, " + std::to_string(max_degree) + "]";
  const long long m = (long long)kv.knots.size();
  if (m < 2 * (p + 1))
    return "knot vector has " + std::to_string(m) + " knots, degree " + std::to_string(p) + " needs at least " +
           std::to_string(2 * (p + 1));
  const auto& t = kv.knots;
  for (long long i = 0; i < m; ++i)
    if (!std::isfinite(t[size_t(i)])) return "knot " + std::to_string(i) + " is not finite";
  for (long long i = 1; i < m; ++i)
    if (t[size_t(i)] < t[size_t(i - 1)]) return "knots decrease at position " + std::to_string(i);
  for (int i = 1; i <= p; ++i) {
    if (t[size_t(i)] != t[0]) return "knot vector is not clamped at its start (first knot must repeat degree+1 times)";
    if (t[size_t(m - 1 - i)] != t[size_t(m - 1)])
      return "knot vector is not clamped at its end (last knot must repeat degree+1 times)";
  }
  if (!(t[size_t(m - 1)] > t[0])) return "knot vector has an empty parameter domain";
  // Interior knots t[p+1 .. m-p-2] must lie strictly inside and repeat at most p times.
  int run = 0;
  for (long long i = p + 1; i <= m - p - 2; ++i) {
    if (!(t[size_t(i)] > t[0] && t[size_t(i)] < t[size_t(m - 1)]))
      return "end knot repeated more than degree+1 times";
    run = (i > p + 1 && t[size_t(i)] == t[size_t(i - 1)]) ? run + 1 : 1;
    if (run > p) return "interior knot " + format_double(t[size_t(i)]) + " repeated more than degree times";
  }
  return {};
}

std::string volume_problem(const SplineVolume& v) {
  long long total = 1;
  static const char* names[3] = {"u", "v", "w"};
  for (int d = 0; d < 3; ++d) {
    const std::string p = knot_vector_problem(v.basis[size_t(d)]);
    if (!p.empty()) return std::string("direction ") + names[d] + ": " + p;
    total *= v.count(d);
    if (total > max_control_points) return "too many control points";
  }
  if (v.control_points.rows() != total)
    return "knot vectors need " + std::to_string(total) + " control points, found " +
           std::to_string(v.control_points.rows());
  if (!v.control_points.allFinite()) return "control point coordinate is not finite";
  if (v.weights.size() != 0) {
    if (v.weights.size() != total)
      return "knot vectors need " + std::to_string(total) + " weights, found " + std::to_string(v.weights.size());
    for (Eigen::Index i = 0; i < v.weights.size(); ++i)
      if (!std::isfinite(v.weights[i]) || !(v.weights[i] > 0))
        return "weight " + std::to_string(i) + " is not a positive finite number";
  }
  return {};
}

namespace {

std::string topology_problem(const Multipatch& mp) {
  const int n = int(mp.patches.size());
  std::set<std::pair<int, int>> used;
  auto face = [&](int patch, int side, const std::string& what) -> std::string {
    if (patch < 0 || patch >= n) return what + ": patch index " + std::to_string(patch) + " out of range";
    if (side < 0 || side > 5) return what + ": side " + std::to_string(side) + " out of range";
    if (!used.insert({patch, side}).second)
      return what + ": face (patch " + std::to_string(patch) + ", side " + std::to_string(side) + ") listed twice";
    return {};
  };
  for (size_t i = 0; i < mp.interfaces.size(); ++i) {
    const PatchInterface& f = mp.interfaces[i];
    const std::string what = "interface " + std::to_string(i);
    std::string p = face(f.patch_a, f.side_a, what);
    if (p.empty()) p = face(f.patch_b, f.side_b, what);
    if (!p.empty()) return p;
    bool seen[3] = {false, false, false};
    for (int d = 0; d < 3; ++d) {
      const int m = f.direction_map[size_t(d)];
      if (m < 0 || m > 2 || seen[m]) return what + ": direction map is not a permutation";
      seen[m] = true;
    }
    if (f.direction_map[size_t(side_direction(f.side_a))] != side_direction(f.side_b))
      return what + ": direction map does not map the normal direction to the normal direction";
  }
  for (size_t i = 0; i < mp.boundary.size(); ++i) {
    const std::string p = face(mp.boundary[i].patch, mp.boundary[i].side, "boundary " + std::to_string(i));
    if (!p.empty()) return p;
  }
  if (!mp.quality.empty() && int(mp.quality.size()) != n)
    return "quality has " + std::to_string(mp.quality.size()) + " entries for " + std::to_string(n) + " patches";
  return {};
}

std::string multipatch_problem(const Multipatch& mp) {
  if (mp.patches.empty()) return "no patches";
  for (size_t i = 0; i < mp.patches.size(); ++i) {
    const std::string p = volume_problem(mp.patches[i]);
    if (!p.empty()) return "patch " + std::to_string(i) + ": " + p;
  }
  return topology_problem(mp);
}

}  // namespace

void check_multipatch(const std::string& file, const Multipatch& multipatch) {
  const std::string p = multipatch_problem(multipatch);
  if (!p.empty()) throw InputError(file, p);
}

void check_multipatch_for_output(const std::string& file, const Multipatch& multipatch) {
  const std::string p = multipatch_problem(multipatch);
  if (!p.empty()) throw OutputError(file, "cannot write: " + p);
}

}  // namespace hexsweep::iga
