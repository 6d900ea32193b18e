#include "iga_export/text_scan.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hexsweep::iga {

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path, "cannot read file");
  if (std::size_t(size) > max_bytes) throw InputError(path, "file is too large");
  in.seekg(0, std::ios::beg);
  std::string text(std::size_t(size), '\0');
  if (size > 0 && !in.read(&text[0], size)) throw InputError(path, "cannot read file");
  return text;
}

TextScanner::TextScanner(const std::string& text, const std::string& file, char comment) : file_(file) {
  int line = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else if (comment != 0 && c == comment) {
      while (i < n && text[i] != '\n') ++i;
    } else {
      std::size_t j = i;
      while (j < n && !(text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n' ||
                        text[j] == '\f' || text[j] == '\v' || (comment != 0 && text[j] == comment)))
        ++j;
      tokens_.push_back({text.substr(i, j - i), line});
      i = j;
    }
  }
}

int TextScanner::line() const {
  if (tokens_.empty()) return 1;
  return pos_ < tokens_.size() ? tokens_[pos_].line : tokens_.back().line;
}

void TextScanner::fail(const std::string& problem) const {
  throw InputError(file_, "line " + std::to_string(line()) + ": " + problem);
}

const std::string& TextScanner::peek() const {
  if (done()) fail("unexpected end of file");
  return tokens_[pos_].text;
}

std::string TextScanner::next(const char* what) {
  if (done()) fail(std::string("unexpected end of file (expected ") + what + ")");
  return tokens_[pos_++].text;
}

void TextScanner::expect(const std::string& keyword) {
  if (done()) fail("unexpected end of file (expected '" + keyword + "')");
  if (tokens_[pos_].text != keyword) fail("expected '" + keyword + "', found '" + tokens_[pos_].text.substr(0, 40) + "'");
  ++pos_;
}

long long TextScanner::next_int(const char* what, long long lo, long long hi) {
  if (done()) fail(std::string("unexpected end of file (expected ") + what + ")");
  long long v = 0;
  if (!parse_int(tokens_[pos_].text, v))
    fail(std::string("expected an integer ") + what + ", found '" + tokens_[pos_].text.substr(0, 40) + "'");
  if (v < lo || v > hi)
    fail(std::string(what) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
         std::to_string(hi) + "]");
  ++pos_;
  return v;
}

double TextScanner::next_double(const char* what) {
  if (done()) fail(std::string("unexpected end of file (expected ") + what + ")");
  double v = 0;
  if (!parse_double(tokens_[pos_].text, v))
    fail(std::string("expected a finite number ") + what + ", found '" + tokens_[pos_].text.substr(0, 40) + "'");
  ++pos_;
  return v;
}

bool TextScanner::skip_to(const std::string& keyword) {
  while (!done()) {
    if (tokens_[pos_++].text == keyword) return true;
  }
  return false;
}

std::vector<std::string> TextScanner::rest_of_line() {
  std::vector<std::string> out;
  if (done()) return out;
  const int l = tokens_[pos_].line;
  while (!done() && tokens_[pos_].line == l) out.push_back(tokens_[pos_++].text);
  return out;
}

bool parse_double(const std::string& s, double& value) {
  if (s.empty() || s.size() > 400) return false;
  // strtod accepts "nan", "inf" and hex floats; the finiteness check rejects the first two.
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return false;
  if (!std::isfinite(v)) return false;
  value = v;
  return true;
}

bool parse_int(const std::string& s, long long& value) {
  if (s.empty() || s.size() > 30) return false;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return false;
  value = v;
  return true;
}

std::string format_double(double value) {
  if (value == 0) return "0";  // also maps -0 to 0: same bytes for the same geometry
  // Same text as printf("%.17g") (std::to_chars with a precision is specified
  // so), several times faster: the text writers spend most of their time here.
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
  return std::string(buf, r.ptr);
}

}  // namespace hexsweep::iga
