#pragma once
// A whole-run time limit (`--time-limit`, "time_limit" in the config) as one
// point in time, passed down by value in the stages' configs (no global
// state). Stages that can spend long check it: the automatic search starts no
// new candidate after it, the optimiser and the untangler stop with what they
// have, the tet mesher's child process is killed at its share of it
// (tetra/isolated.h), and a stage boundary reached after it, before any hex
// mesh exists, ends the run with a TimeLimitError (exit 8, docs/exit-codes.md).
//
//   Deadline d = Deadline::in_seconds(50);  // 50 s from now; <= 0: none
//   d.expired()       true once the time has come (never for none)
//   d.remaining()     seconds left (infinity for none, 0 once expired)
//   d.share(0.5)      a deadline half of the remaining time from now
//   d.earlier(3)      a deadline 3 s before this one (time kept for what follows)
//   d.limit()         the whole limit in seconds, for messages (0: none)
//   d.span()          the seconds this deadline gave when made (a share: its part)
#include <algorithm>
#include <chrono>
#include <limits>

namespace hexsweep {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  Deadline() = default;  // none: never expires

  static Deadline in_seconds(double seconds) {
    Deadline d;
    if (seconds > 0) {
      d.set_ = true;
      d.limit_ = seconds;
      d.span_ = seconds;
      d.at_ =
          Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    }
    return d;
  }

  bool set() const { return set_; }
  double limit() const { return limit_; }
  double span() const { return span_; }
  bool expired() const { return set_ && Clock::now() >= at_; }

  double remaining() const {
    if (!set_) return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(at_ - Clock::now()).count());
  }

  // `fraction` (0..1] of the time left, from now; the whole limit stays the
  // same for messages. None stays none.
  Deadline share(double fraction) const {
    if (!set_) return *this;
    Deadline d = *this;
    d.span_ = std::clamp(fraction, 0.0, 1.0) * remaining();
    d.at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(d.span_));
    return d;
  }

  // `seconds` (>= 0) before this deadline, never before now; none stays none.
  Deadline earlier(double seconds) const {
    if (!set_) return *this;
    Deadline d = *this;
    d.span_ = std::max(0.0, remaining() - std::max(0.0, seconds));
    d.at_ =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(d.span_));
    return d;
  }

 private:
  bool set_ = false;
  double limit_ = 0, span_ = 0;
  Clock::time_point at_{};
};

}  // namespace hexsweep
