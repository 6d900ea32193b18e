#include "report/svg_charts.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "report/html_text.h"

namespace hexsweep {

ReportHistogram make_histogram(const std::vector<double>& values, const std::vector<double>& edges) {
  ReportHistogram h;
  h.edges = edges;
  if (edges.size() < 2) return h;
  h.counts.assign(edges.size() - 1, 0);
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    const auto it = std::upper_bound(edges.begin(), edges.end(), v);
    const long bin = std::clamp<long>(long(it - edges.begin()) - 1, 0, long(h.counts.size()) - 1);
    ++h.counts[size_t(bin)];
  }
  return h;
}

std::string histogram_svg(const ReportHistogram& h, const std::string& title, const std::string& x_label,
                          double bad_below) {
  const int W = 460, H = 230, left = 44, right = 12, top = 26, bottom = 42;
  std::ostringstream s;
  s << "<svg class=\"chart\" viewBox=\"0 0 " << W << ' ' << H << "\" width=\"" << W << "\" height=\"" << H
    << "\" role=\"img\"><title>" << html::escape(title) << "</title>";
  s << "<text x=\"" << left << "\" y=\"16\" class=\"chart-title\">" << html::escape(title) << "</text>";
  if (h.counts.empty() || h.edges.size() != h.counts.size() + 1) {
    s << "<text x=\"" << W / 2 << "\" y=\"" << H / 2 << "\" text-anchor=\"middle\" class=\"muted\">no data</text></svg>";
    return s.str();
  }
  const long long peak = std::max<long long>(1, *std::max_element(h.counts.begin(), h.counts.end()));
  const double pw = W - left - right, ph = H - top - bottom;
  const double lo = h.edges.front(), hi = h.edges.back();
  auto x_of = [&](double v) { return left + (v - lo) / (hi - lo) * pw; };
  // Axes.
  s << "<line class=\"axis\" x1=\"" << left << "\" y1=\"" << top + ph << "\" x2=\"" << left + pw << "\" y2=\""
    << top + ph << "\"/>";
  s << "<line class=\"axis\" x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << top + ph
    << "\"/>";
  s << "<text x=\"" << left - 4 << "\" y=\"" << top + 4 << "\" text-anchor=\"end\" class=\"tick\">" << peak
    << "</text>";
  s << "<text x=\"" << left - 4 << "\" y=\"" << top + ph << "\" text-anchor=\"end\" class=\"tick\">0</text>";
  for (size_t i = 0; i < h.counts.size(); ++i) {
    const double x0 = x_of(h.edges[i]), x1 = x_of(h.edges[i + 1]);
    const double bh = ph * double(h.counts[i]) / double(peak);
    const bool bad = h.edges[i + 1] <= bad_below;
    s << "<rect class=\"" << (bad ? "bar bad" : "bar") << "\" x=\"" << html::coord(x0 + 0.5) << "\" y=\""
      << html::coord(top + ph - bh) << "\" width=\"" << html::coord(std::max(0.5, x1 - x0 - 1)) << "\" height=\""
      << html::coord(bh) << "\"><title>[" << html::format_number(h.edges[i]) << ", "
      << html::format_number(h.edges[i + 1]) << "): " << h.counts[i] << "</title></rect>";
    if (h.counts[i] > 0 && x1 - x0 >= 14)
      s << "<text x=\"" << html::coord(0.5 * (x0 + x1)) << "\" y=\"" << html::coord(top + ph - bh - 3)
        << "\" text-anchor=\"middle\" class=\"count\">" << h.counts[i] << "</text>";
  }
  // Edge labels where they fit: greedily left to right at least 30 units
  // apart, the last edge always (dropping its left neighbour if needed).
  std::vector<size_t> shown_edges;
  const double gap = 30;
  for (size_t i = 0; i < h.edges.size(); ++i) {
    const double x = x_of(h.edges[i]);
    if (!shown_edges.empty() && x - x_of(h.edges[shown_edges.back()]) < gap) {
      if (i + 1 != h.edges.size()) continue;
      if (shown_edges.size() > 1) shown_edges.pop_back();
      else continue;
    }
    shown_edges.push_back(i);
  }
  for (size_t i : shown_edges)
    s << "<text x=\"" << html::coord(x_of(h.edges[i])) << "\" y=\"" << top + ph + 14
      << "\" text-anchor=\"middle\" class=\"tick\">" << html::format_number(h.edges[i], 2) << "</text>";
  s << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 6 << "\" text-anchor=\"middle\" class=\"axis-label\">"
    << html::escape(x_label) << "</text></svg>";
  return s.str();
}

std::string bar_chart_svg(const std::vector<std::pair<std::string, double>>& bars, const std::string& title,
                          const std::string& unit) {
  const int W = 460, row = 18, top = 26, label_w = 120, value_w = 70;
  const int H = top + row * int(std::max<size_t>(1, bars.size())) + 8;
  std::ostringstream s;
  s << "<svg class=\"chart\" viewBox=\"0 0 " << W << ' ' << H << "\" width=\"" << W << "\" height=\"" << H
    << "\" role=\"img\"><title>" << html::escape(title) << "</title>";
  s << "<text x=\"4\" y=\"16\" class=\"chart-title\">" << html::escape(title) << "</text>";
  if (bars.empty()) {
    s << "<text x=\"" << W / 2 << "\" y=\"" << top + 12 << "\" text-anchor=\"middle\" class=\"muted\">no data</text></svg>";
    return s.str();
  }
  double peak = 0;
  for (const auto& b : bars)
    if (std::isfinite(b.second)) peak = std::max(peak, b.second);
  if (peak <= 0) peak = 1;
  const double pw = W - label_w - value_w - 8;
  for (size_t i = 0; i < bars.size(); ++i) {
    const double y = top + row * double(i);
    const double v = std::isfinite(bars[i].second) ? std::max(0.0, bars[i].second) : 0.0;
    s << "<text x=\"" << label_w - 6 << "\" y=\"" << html::coord(y + 12.5) << "\" text-anchor=\"end\" class=\"tick\">"
      << html::escape(bars[i].first) << "</text>";
    s << "<rect class=\"bar\" x=\"" << label_w << "\" y=\"" << html::coord(y + 3) << "\" width=\""
      << html::coord(std::max(0.5, pw * v / peak)) << "\" height=\"" << row - 5 << "\"/>";
    s << "<text x=\"" << html::coord(label_w + pw * v / peak + 4) << "\" y=\"" << html::coord(y + 12.5)
      << "\" class=\"count\">" << html::format_number(bars[i].second) << ' ' << html::escape(unit) << "</text>";
  }
  s << "</svg>";
  return s.str();
}

}  // namespace hexsweep
