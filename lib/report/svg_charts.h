#pragma once
// Inline-SVG charts for report.html: histograms and horizontal bar charts.
// Every number drawn comes from the arguments; nothing is estimated.
#include <string>
#include <utility>
#include <vector>

#include "report/run_report.h"

namespace hexsweep {

// Histogram as an <svg>: one bar per bin, bars of bins whose upper edge is
// <= `bad_below` drawn in the warning colour (e.g. 0 for inverted elements),
// the count on top of each non-empty bar, edge values on the x axis.
// Precondition: h.edges.size() == h.counts.size() + 1 (else an SVG saying "no data").
std::string histogram_svg(const ReportHistogram& h, const std::string& title, const std::string& x_label,
                          double bad_below = 0.0);

// Horizontal bars, one per (label, value), value printed after the bar with `unit`.
std::string bar_chart_svg(const std::vector<std::pair<std::string, double>>& bars, const std::string& title,
                          const std::string& unit);

// Histogram of `values` over fixed `edges` (values outside go to the first/last bin; NaN skipped).
ReportHistogram make_histogram(const std::vector<double>& values, const std::vector<double>& edges);

}  // namespace hexsweep
