#pragma once
// Strict whitespace tokenizer shared by the text readers (GeoPDEs, MFEM, G+Smo
// number lists). Every failure throws InputError(file, "line N: problem"), so a
// malformed file gives one readable line and never a crash or a silent default.
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/error.h"

namespace hexsweep::iga {

// Reads a whole file into memory; throws InputError if it cannot be opened or is
// larger than `max_bytes` (a guard against feeding us a disk image).
std::string read_text_file(const std::string& path, std::size_t max_bytes = std::size_t(1) << 31);

// Tokens of `text` in order, with their 1-based line numbers. `comment` starts a
// comment that runs to the end of the line (0: no comments).
class TextScanner {
 public:
  TextScanner(const std::string& text, const std::string& file, char comment = '#');

  bool done() const { return pos_ >= tokens_.size(); }
  std::size_t remaining() const { return tokens_.size() - pos_; }
  int line() const;  // line of the next token (last line when done)
  const std::string& file() const { return file_; }

  const std::string& peek() const;  // throws at end of input
  std::string next(const char* what);
  void expect(const std::string& keyword);  // next token must equal keyword
  // Integer in [lo, hi]; `what` names the quantity in the error message.
  long long next_int(const char* what, long long lo, long long hi);
  // Finite double (NaN and infinities are rejected).
  double next_double(const char* what);
  // Skips tokens until the token `keyword` (consumed); false at end of input.
  bool skip_to(const std::string& keyword);
  // All tokens of the current line from the next token on (line-oriented formats).
  std::vector<std::string> rest_of_line();

  [[noreturn]] void fail(const std::string& problem) const;

 private:
  struct Token {
    std::string text;
    int line;
  };
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string file_;
};

// Parses a finite double from the whole of `s` (strtod, C locale); false if s is
// not entirely a number or not finite.
bool parse_double(const std::string& s, double& value);
bool parse_int(const std::string& s, long long& value);

// 17 significant digits: enough to round-trip every double exactly.
std::string format_double(double value);

}  // namespace hexsweep::iga
