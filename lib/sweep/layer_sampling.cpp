#include "sweep/layer_sampling.h"

#include <algorithm>
#include <cmath>

#include "mesh/error.h"

namespace hexsweep {

double layout_distance(const SliceLayout& a, const SliceLayout& b) {
  if (a.V.rows() != b.V.rows() || a.V.rows() == 0)
    throw InternalError("layout_distance: layouts of different numbering");
  return (a.V - b.V).rowwise().norm().mean();
}

double mean_layout_edge(const SliceLayout& layout) {
  const LayoutTopology topo = layout_topology(layout.resolution);
  double sum = 0;
  for (int q = 0; q < topo.quads.rows(); ++q)
    for (int e = 0; e < 4; ++e)
      sum += (layout.V.row(topo.quads(q, e)) - layout.V.row(topo.quads(q, (e + 1) % 4))).norm();
  return sum / double(4 * topo.quads.rows());
}

std::vector<double> chain_arc_length(const std::vector<SliceLayout>& chain) {
  std::vector<double> s(chain.size(), 0.0);
  for (size_t i = 1; i < chain.size(); ++i) s[i] = s[i - 1] + layout_distance(chain[i - 1], chain[i]);
  return s;
}

namespace {
// The chain's mean in-slice size, sampled at a few layouts: sizes vary
// smoothly along a sweep.
double sampled_edge(const std::vector<SliceLayout>& chain) {
  double h = 0;
  const int samples = std::min<int>(int(chain.size()), 9);
  for (int k = 0; k < samples; ++k) {
    const size_t i = samples == 1 ? 0 : size_t(std::lround(double(k) * double(chain.size() - 1) / (samples - 1)));
    h += mean_layout_edge(chain[i]) / samples;
  }
  return h;
}
}  // namespace

std::vector<double> graded_arc_length(const std::vector<SliceLayout>& chain) {
  std::vector<double> s = chain_arc_length(chain);
  const double h_mean = sampled_edge(chain);
  if (!(h_mean > 0)) return s;
  std::vector<double> h(chain.size());
  for (size_t i = 0; i < chain.size(); ++i) h[i] = mean_layout_edge(chain[i]);
  // Layers may be up to kAspect times thicker than the local cells are wide
  // before they are graded: the ordinary size variation along a sweep then
  // changes nothing (the factor is exactly 1, positions stay bit for bit).
  constexpr double kAspect = 1.5;
  std::vector<double> g(chain.size(), 0.0);
  for (size_t i = 1; i < chain.size(); ++i) {
    const double local = kAspect * 0.5 * (h[i - 1] + h[i]);
    const double ds = s[i] - s[i - 1];
    g[i] = g[i - 1] + (local < h_mean && local > 0 ? ds * (h_mean / local) : ds);
  }
  return g;
}

int default_layer_count(const std::vector<SliceLayout>& chain, double scale) {
  if (chain.empty()) throw InternalError("default_layer_count: empty chain");
  const double length = graded_arc_length(chain).back();
  const double h = sampled_edge(chain);
  if (!(h > 0) || !(scale > 0)) return 1;
  return std::max(1, int(std::lround(length / (scale * h))));
}

namespace {
SliceLayout blend(const SliceLayout& a, const SliceLayout& b, double t) {
  SliceLayout r = t < 0.5 ? a : b;
  r.V = (1 - t) * a.V + t * b.V;
  if (a.uv.rows() == b.uv.rows() && a.uv.rows() == a.V.rows()) r.uv = (1 - t) * a.uv + t * b.uv;
  r.value = (1 - t) * a.value + t * b.value;
  for (size_t c = 0; c < 4; ++c) {
    r.boundary_corners[c] = (1 - t) * a.boundary_corners[c] + t * b.boundary_corners[c];
    r.inner_corners[c] = (1 - t) * a.inner_corners[c] + t * b.inner_corners[c];
  }
  if (t > 0 && t < 1) r.corner_rule = "interpolated";
  return r;
}
}  // namespace

std::vector<SliceLayout> resample_layouts(const std::vector<SliceLayout>& chain, int n_w) {
  if (chain.empty() || n_w < 1) throw InternalError("resample_layouts: empty chain or n_w < 1");
  const std::vector<double> s = graded_arc_length(chain);
  std::vector<SliceLayout> out;
  out.reserve(size_t(n_w) + 1);
  if (chain.size() == 1 || !(s.back() > 0)) throw TopologyError("sweep has zero length: cannot stack hex layers");
  size_t seg = 0;
  for (int k = 0; k <= n_w; ++k) {
    const double target = s.back() * double(k) / n_w;
    if (k == 0) { out.push_back(chain.front()); continue; }
    if (k == n_w) { out.push_back(chain.back()); continue; }
    while (seg + 2 < chain.size() && s[seg + 1] < target) ++seg;
    const double len = s[seg + 1] - s[seg];
    const double t = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(blend(chain[seg], chain[seg + 1], t));
  }
  return out;
}

}  // namespace hexsweep
