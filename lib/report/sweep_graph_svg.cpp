#include "report/sweep_graph_svg.h"

#include <algorithm>
#include <functional>
#include <sstream>

#include "report/html_text.h"

namespace hexsweep {
namespace {

using html::coord;
using html::escape;
using html::format_number;

// Event id from "split N" / "merge N" (-1 for "min", "max", "cut ...").
int event_of(const std::string& end) {
  for (const char* kind : {"split ", "merge "}) {
    const std::string k(kind);
    if (end.rfind(k, 0) == 0) {
      try {
        return std::stoi(end.substr(k.size()));
      } catch (...) {
        return -1;
      }
    }
  }
  return -1;
}

// Lane per branch: depth-first through the events from branch 0, so the
// parts of an event take consecutive lanes next to the branch they leave.
std::vector<int> lanes(const HexReport::Branching& b) {
  const int nb = int(b.branches.size());
  std::vector<int> lane(size_t(nb), -1);
  int next = 0;
  std::function<void(int)> visit = [&](int k) {
    if (k < 0 || k >= nb || lane[size_t(k)] >= 0) return;
    lane[size_t(k)] = next++;
    for (const std::string& end : {b.branches[size_t(k)].start, b.branches[size_t(k)].end}) {
      const int e = event_of(end);
      if (e < 0 || e >= int(b.events.size())) continue;
      for (int x : b.events[size_t(e)].below) visit(x);
      for (int x : b.events[size_t(e)].above) visit(x);
    }
  };
  for (int k = 0; k < nb; ++k) visit(k);
  return lane;
}

std::string resolution_text(const std::array<int, 3>& r) {
  return std::to_string(r[0]) + "x" + std::to_string(r[1]) + "+" + std::to_string(r[2]);
}

}  // namespace

std::string sweep_graph_svg(const HexReport::Branching& b) {
  const int nb = int(b.branches.size());
  bool by_u = nb > 0;
  int max_level = 1;
  for (const auto& x : b.branches) {
    by_u = by_u && x.u[0] >= 0 && x.u[1] >= 0;
    max_level = std::max(max_level, x.last_level + 1);
  }
  auto start_of = [&](int k) { return by_u ? b.branches[size_t(k)].u[0] : double(b.branches[size_t(k)].first_level) / max_level; };
  auto end_of = [&](int k) { return by_u ? b.branches[size_t(k)].u[1] : double(b.branches[size_t(k)].last_level) / max_level; };
  const std::vector<int> lane = lanes(b);
  const int rows = std::max(1, nb);
  const double left = 70, right = 70, top = 22, row_h = 26, W = 760;
  const double closure_room = b.closures.empty() ? 0 : 14.0 * double(b.closures.size()) + 8;
  const double plot_h = rows * row_h, H = top + plot_h + closure_room + 40;
  auto X = [&](double t) { return left + std::clamp(t, 0.0, 1.0) * (W - left - right); };
  auto Y = [&](int k) { return top + (lane[size_t(k)] + 0.5) * row_h; };
  std::ostringstream s;
  s << "<svg class=\"sweep-graph\" viewBox=\"0 0 " << W << ' ' << coord(H) << "\" width=\"" << W << "\" height=\""
    << coord(H) << "\" role=\"img\"><title>sweep graph: " << nb << " branches, " << b.events.size() << " events, "
    << b.closures.size() << " closures</title>";
  // Axis.
  const double axis_y = top + plot_h + closure_room + 8;
  s << "<line x1=\"" << coord(X(0)) << "\" y1=\"" << coord(axis_y) << "\" x2=\"" << coord(X(1)) << "\" y2=\""
    << coord(axis_y) << "\" stroke=\"#888\"/>";
  for (int k = 0; k <= 4; ++k) {
    const double t = k / 4.0;
    s << "<line x1=\"" << coord(X(t)) << "\" y1=\"" << coord(axis_y) << "\" x2=\"" << coord(X(t)) << "\" y2=\""
      << coord(axis_y + 4) << "\" stroke=\"#888\"/><text x=\"" << coord(X(t)) << "\" y=\"" << coord(axis_y + 16)
      << "\" text-anchor=\"middle\" font-size=\"11\">" << format_number(by_u ? t : t * max_level, 3) << "</text>";
  }
  s << "<text x=\"" << coord(X(1) + 8) << "\" y=\"" << coord(axis_y + 4) << "\" font-size=\"11\">"
    << (by_u ? "u" : "level") << "</text>";
  // Events: a vertical line across the lanes of their branches, a dot on each.
  for (size_t e = 0; e < b.events.size(); ++e) {
    const auto& ev = b.events[e];
    std::vector<int> members(ev.below);
    members.insert(members.end(), ev.above.begin(), ev.above.end());
    members.erase(std::remove_if(members.begin(), members.end(), [&](int k) { return k < 0 || k >= nb; }),
                  members.end());
    if (members.empty()) continue;
    double lo = 1e300, hi = -1e300;
    for (int k : members) lo = std::min(lo, Y(k)), hi = std::max(hi, Y(k));
    const double x = X(by_u ? ev.value : 0.5 * (end_of(ev.below.empty() ? members[0] : ev.below[0]) + start_of(ev.above.empty() ? members[0] : ev.above[0])));
    s << "<g class=\"event\" data-event=\"" << e << "\"><title>" << escape(ev.kind) << " " << e << " at u = "
      << format_number(ev.value, 4) << ": branches";
    for (int k : ev.below) s << ' ' << k;
    s << " -&gt;";
    for (int k : ev.above) s << ' ' << k;
    s << "</title><line x1=\"" << coord(x) << "\" y1=\"" << coord(lo) << "\" x2=\"" << coord(x) << "\" y2=\""
      << coord(hi) << "\" stroke=\"#c05000\" stroke-width=\"2\"/>";
    for (int k : ev.below)
      s << "<line x1=\"" << coord(X(end_of(k))) << "\" y1=\"" << coord(Y(k)) << "\" x2=\"" << coord(x) << "\" y2=\""
        << coord(Y(k)) << "\" stroke=\"#c05000\"/>";
    for (int k : ev.above)
      s << "<line x1=\"" << coord(x) << "\" y1=\"" << coord(Y(k)) << "\" x2=\"" << coord(X(start_of(k)))
        << "\" y2=\"" << coord(Y(k)) << "\" stroke=\"#c05000\"/>";
    s << "<text x=\"" << coord(x + 3) << "\" y=\"" << coord(lo - 4) << "\" font-size=\"10\" fill=\"#c05000\">"
      << escape(ev.kind) << ' ' << e << "</text></g>";
  }
  // Branches.
  for (int k = 0; k < nb; ++k) {
    const auto& x = b.branches[size_t(k)];
    const double x0 = X(start_of(k)), x1 = std::max(X(end_of(k)), x0 + 2);
    s << "<rect class=\"branch\" data-branch=\"" << k << "\" x=\"" << coord(x0) << "\" y=\"" << coord(Y(k) - 7)
      << "\" width=\"" << coord(x1 - x0) << "\" height=\"14\" rx=\"3\" fill=\"#4a78b0\"><title>branch " << k
      << ": levels " << x.first_level << "-" << x.last_level << ", layout " << resolution_text(x.resolution) << ", "
      << x.layers << " hex layers, from " << escape(x.start) << " to " << escape(x.end) << "</title></rect>";
    // The layout inside the bar when it fits, else after it.
    const bool inside = x1 - x0 > 64;
    s << "<text x=\"" << coord(x0 - 4) << "\" y=\"" << coord(Y(k) + 4) << "\" text-anchor=\"end\" font-size=\"11\">"
      << k << "</text><text x=\"" << coord(inside ? 0.5 * (x0 + x1) : x1 + 4) << "\" y=\"" << coord(Y(k) + 4)
      << "\" font-size=\"10\"" << (inside ? " text-anchor=\"middle\" fill=\"#fff\"" : "") << ">"
      << resolution_text(x.resolution) << "</text>";
  }
  // Closures: out past the right end, below the lanes, back in from the left.
  for (size_t c = 0; c < b.closures.size(); ++c) {
    const auto& cl = b.closures[c];
    if (cl.from < 0 || cl.from >= nb || cl.to < 0 || cl.to >= nb) continue;
    const double xa = X(end_of(cl.from)), ya = Y(cl.from), xb = X(start_of(cl.to)), yb = Y(cl.to);
    const double yl = top + plot_h + 8 + 14.0 * double(c), xr = W - right + 30, xl = left - 30;
    s << "<path class=\"closure\" data-cut=\"" << escape(cl.cut) << "\" d=\"M " << coord(xa) << ' ' << coord(ya)
      << " L " << coord(xr) << ' ' << coord(ya) << " L " << coord(xr) << ' ' << coord(yl) << " L " << coord(xl) << ' '
      << coord(yl) << " L " << coord(xl) << ' ' << coord(yb) << " L " << coord(xb) << ' ' << coord(yb)
      << "\" fill=\"none\" stroke=\"#2a8a2a\" stroke-dasharray=\"5 3\"><title>closed across " << escape(cl.cut)
      << ": branch " << cl.from << " meets branch " << cl.to;
    if (cl.rotation) s << ", turned by " << cl.rotation << " quarter(s)";
    s << "</title></path><text x=\"" << coord(0.5 * (xl + xr)) << "\" y=\"" << coord(yl - 2)
      << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#2a8a2a\">" << escape(cl.cut) << "</text>";
  }
  s << "</svg>";
  return s.str();
}

std::string sweep_section_html(const RunReport& r) {
  if (!r.hex || !r.hex->branching) return "";
  const HexReport::Branching& b = *r.hex->branching;
  int splits = 0;
  for (const auto& e : b.events) splits += e.kind == "split";
  std::ostringstream out;
  out << "<section id=\"sweep\"><h2>Sweep</h2><p>The level sets split and merge: " << b.branches.size()
      << " branches, " << splits << " split" << (splits == 1 ? "" : "s") << ", " << b.events.size() - size_t(splits)
      << " merge" << (b.events.size() - size_t(splits) == 1 ? "" : "s");
  if (!b.closures.empty())
    out << ", closed across " << b.closures.size() << " cut" << (b.closures.size() == 1 ? "" : "s");
  out << "; junctions " << escape(b.bifurcation) << " (docs/bifurcations.md).</p>" << sweep_graph_svg(b);
  out << "<table class=\"data\"><caption>branches</caption><thead><tr><th>branch</th><th>levels</th><th>u</th>"
         "<th>slices</th><th>hex layers</th><th class=\"l\">layout</th><th class=\"l\">start</th><th class=\"l\">end"
         "</th></tr></thead><tbody>";
  for (size_t k = 0; k < b.branches.size(); ++k) {
    const auto& x = b.branches[k];
    out << "<tr><td>" << k << "</td><td>" << x.first_level << "&ndash;" << x.last_level << "</td><td>"
        << (x.u[0] >= 0 ? format_number(x.u[0], 4) + "&ndash;" + format_number(x.u[1], 4) : std::string("&mdash;"))
        << "</td><td>" << x.slices << "</td><td>" << x.layers << "</td><td class=\"l\">" << resolution_text(x.resolution)
        << "</td><td class=\"l\">" << escape(x.start) << "</td><td class=\"l\">" << escape(x.end) << "</td></tr>";
  }
  out << "</tbody></table>";
  if (!b.events.empty()) {
    out << "<table class=\"data\"><caption>splits and merges</caption><thead><tr><th>event</th><th class=\"l\">kind"
           "</th><th>u</th><th class=\"l\">below</th><th class=\"l\">above</th><th>junction hexes</th><th>crotch</th>"
           "<th>bridge</th></tr></thead><tbody>";
    for (size_t e = 0; e < b.events.size(); ++e) {
      const auto& ev = b.events[e];
      auto list = [](const std::vector<int>& v) {
        std::string t;
        for (size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + std::to_string(v[i]);
        return t;
      };
      out << "<tr><td>" << e << "</td><td class=\"l\">" << escape(ev.kind) << "</td><td>" << format_number(ev.value, 4)
          << "</td><td class=\"l\">" << list(ev.below) << "</td><td class=\"l\">" << list(ev.above) << "</td><td>"
          << ev.hexes << "</td><td>" << ev.crotch_hexes << "</td><td>" << ev.bridge_hexes << "</td></tr>";
    }
    out << "</tbody></table>";
  }
  if (!b.closures.empty()) {
    out << "<table class=\"data\"><caption>closures across cuts</caption><thead><tr><th class=\"l\">cut</th>"
           "<th>ending branch</th><th>starting branch</th><th>quarter turns</th></tr></thead><tbody>";
    for (const auto& c : b.closures)
      out << "<tr><td class=\"l\">" << escape(c.cut) << "</td><td>" << c.from << "</td><td>" << c.to << "</td><td>"
          << c.rotation << "</td></tr>";
    out << "</tbody></table>";
  }
  out << "</section>";
  return out.str();
}

}  // namespace hexsweep
