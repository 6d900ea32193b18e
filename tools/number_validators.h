#pragma once
// CLI11 checks for numeric options whose message says what is wrong in a few
// words ("--element-size: -1: must be greater than 0"), where CLI11's
// NonNegativeNumber and PositiveNumber print the whole range of a double
// (a 300-digit upper bound).
#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace hexsweep::cli {

namespace detail {
// `positive`: > 0, else >= 0. `name` is what --help shows for the value.
inline CLI::Validator number_at_least_zero(bool positive, const std::string& name) {
  return CLI::Validator(
      [positive](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
          return text + ": not a number";
        if (positive ? !(value > 0) : !(value >= 0))
          return text + (positive ? ": must be greater than 0" : ": must be 0 or more");
        return "";
      },
      name);
}
}  // namespace detail

// A finite number >= 0.
inline const CLI::Validator non_negative_number = detail::number_at_least_zero(false, "NUMBER >= 0");
// A finite number > 0.
inline const CLI::Validator positive_number = detail::number_at_least_zero(true, "NUMBER > 0");

}  // namespace hexsweep::cli
