#pragma once
// Small text helpers for report.html: escaping and number formatting.
#include <string>

namespace hexsweep::html {

// Escapes & < > " ' for use in element text and quoted attribute values.
std::string escape(const std::string& text);

// Number with `digits` significant digits, no exponent for ordinary magnitudes
// (e.g. 0.412, 1234, 3.1e-05); "n/a" for NaN/inf.
std::string format_number(double value, int digits = 3);

// Integer as plain digits (no grouping: easy to copy and to compare with report.json).
std::string format_count(long long value);

// Shortest text that reads back as exactly `value` (for data-value attributes); "nan" if not finite.
std::string exact_number(double value);

// SVG coordinate with one decimal.
std::string coord(double value);

}  // namespace hexsweep::html
