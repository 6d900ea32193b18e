// Legacy VTK (.vtk) hex reader: DATASET UNSTRUCTURED_GRID, ASCII or BINARY
// (big-endian), both the classic "CELLS n size" layout (counts before each
// cell) and the 5.1 layout (OFFSETS + CONNECTIVITY arrays). Reference: "VTK
// File Formats", simple legacy formats.
#include <cmath>
#include <cstdint>
#include <array>
#include <cctype>
#include <cstring>
#include <sstream>

#include "io/hex_readers.h"
#include "mesh/error.h"

namespace hexsweep::detail {
namespace {

class Reader {
 public:
  Reader(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  // Next whitespace-separated word; throws at end of file.
  std::string word(const std::string& what) {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (pos_ >= text_.size()) throw InputError(path_, "truncated VTK file (ended while reading " + what + ")");
    const size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  // True if the next word is `w` (without consuming binary data otherwise).
  bool next_is(const std::string& w) {
    size_t p = pos_;
    while (p < text_.size() && std::isspace(static_cast<unsigned char>(text_[p]))) ++p;
    return text_.compare(p, w.size(), w) == 0;
  }
  bool at_end() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    return pos_ >= text_.size();
  }
  std::string line(const std::string& what) {
    if (pos_ >= text_.size()) throw InputError(path_, "truncated VTK file (no " + what + ")");
    const size_t e = text_.find('\n', pos_);
    std::string l = text_.substr(pos_, e == std::string::npos ? std::string::npos : e - pos_);
    pos_ = e == std::string::npos ? text_.size() : e + 1;
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return l;
  }
  long integer(const std::string& what) {
    const std::string w = word(what);
    char* end = nullptr;
    const long v = std::strtol(w.c_str(), &end, 10);
    if (end == w.c_str() || *end) throw InputError(path_, "VTK " + what + ": '" + w + "' is not an integer");
    return v;
  }
  // n values of the given VTK type, ASCII or big-endian binary.
  std::vector<double> values(long n, const std::string& type, bool binary, const std::string& what) {
    // Every value takes at least one byte (binary) or two characters (ASCII).
    if (n < 0 || size_t(n) > text_.size() - pos_)
      throw InputError(path_, "VTK " + what + ": count " + std::to_string(n) + " does not fit the file (truncated?)");
    std::vector<double> out(static_cast<size_t>(n));
    if (!binary) {
      for (long i = 0; i < n; ++i) {
        const std::string w = word(what);
        char* end = nullptr;
        out[size_t(i)] = std::strtod(w.c_str(), &end);
        if (end == w.c_str() || *end) throw InputError(path_, "VTK " + what + ": '" + w + "' is not a number");
      }
      return out;
    }
    // Binary data starts after the single newline that ends the header line.
    const int size = type_size(type, what);
    if (pos_ < text_.size() && text_[pos_] == '\r') ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
    if (text_.size() - pos_ < size_t(n) * size_t(size))
      throw InputError(path_, "truncated VTK file (binary " + what + " needs " + std::to_string(n * size) + " bytes)");
    for (long i = 0; i < n; ++i) {
      unsigned char b[8];
      for (int k = 0; k < size; ++k) b[k] = static_cast<unsigned char>(text_[pos_ + size_t(size - 1 - k)]);  // BE -> LE
      pos_ += size_t(size);
      out[size_t(i)] = decode(b, type);
    }
    return out;
  }

 private:
  int type_size(const std::string& t, const std::string& what) const {
    if (t == "float" || t == "int" || t == "unsigned_int") return 4;
    if (t == "double" || t == "long" || t == "unsigned_long" || t == "vtktypeint64" || t == "vtktypeuint64") return 8;
    if (t == "short" || t == "unsigned_short") return 2;
    if (t == "char" || t == "unsigned_char" || t == "bit") return 1;
    throw InputError(path_, "VTK " + what + ": unknown data type '" + t + "'");
  }
  static double decode(const unsigned char* b, const std::string& t) {
    auto as = [&](auto v) {
      std::memcpy(&v, b, sizeof v);
      return double(v);
    };
    if (t == "float") return as(float());
    if (t == "double") return as(double());
    if (t == "int") return as(std::int32_t());
    if (t == "unsigned_int") return as(std::uint32_t());
    if (t == "long" || t == "vtktypeint64") return as(std::int64_t());
    if (t == "unsigned_long" || t == "vtktypeuint64") return as(std::uint64_t());
    if (t == "short") return as(std::int16_t());
    if (t == "unsigned_short") return as(std::uint16_t());
    if (t == "char") return as(std::int8_t());
    return as(std::uint8_t());
  }
  const std::string& path_;
  const std::string& text_;
  size_t pos_ = 0;
};

}  // namespace

HexMesh read_hex_vtk_legacy(const std::string& path, const std::string& text) {
  Reader r(path, text);
  const std::string magic = r.line("header");
  if (magic.rfind("# vtk DataFile Version", 0) != 0)
    throw InputError(path, "not a legacy VTK file (first line is not '# vtk DataFile Version ...')");
  r.line("title");
  const std::string mode = r.word("ASCII/BINARY");
  if (mode != "ASCII" && mode != "BINARY") throw InputError(path, "legacy VTK: expected ASCII or BINARY, found '" + mode + "'");
  const bool binary = mode == "BINARY";
  if (r.word("DATASET") != "DATASET") throw InputError(path, "legacy VTK: no DATASET line");
  const std::string dataset = r.word("dataset type");
  if (dataset != "UNSTRUCTURED_GRID")
    throw InputError(path, "legacy VTK dataset " + dataset + " (only UNSTRUCTURED_GRID hex meshes are read)");

  std::vector<double> points, cells, offsets, conn, types;
  long np = -1, nc = -1;
  bool new_layout = false;
  while (!r.at_end()) {
    const std::string key = r.word("section");
    if (key == "POINTS") {
      np = r.integer("point count");
      points = r.values(3 * np, r.word("point type"), binary, "points");
    } else if (key == "CELLS") {
      const long a = r.integer("cell count"), b = r.integer("cell list size");
      if (r.next_is("OFFSETS")) {  // version 5.1: a = offsets count (cells + 1), b = connectivity size
        r.word("OFFSETS");
        new_layout = true;
        nc = a - 1;
        offsets = r.values(a, r.word("offset type"), binary, "offsets");
        if (r.word("CONNECTIVITY") != "CONNECTIVITY") throw InputError(path, "legacy VTK 5.1: CONNECTIVITY expected after OFFSETS");
        conn = r.values(b, r.word("connectivity type"), binary, "connectivity");
      } else {
        nc = a;  // classic layout: "n i0 .. in-1" per cell, stored as int
        cells = r.values(b, "int", binary, "cells");
      }
    } else if (key == "CELL_TYPES") {
      const long n = r.integer("cell type count");
      types = r.values(n, "int", binary, "cell types");
    } else if (key == "POINT_DATA" || key == "CELL_DATA" || key == "FIELD" || key == "METADATA") {
      break;  // attribute data follows; the geometry is complete
    } else {
      throw InputError(path, "legacy VTK: unexpected keyword '" + key + "'");
    }
  }
  if (np < 0) throw InputError(path, "legacy VTK: no POINTS section");
  if (nc < 0) throw InputError(path, "legacy VTK: no CELLS section");
  if (long(types.size()) != nc) throw InputError(path, "legacy VTK: CELL_TYPES count differs from CELLS count");

  HexMesh m;
  m.V.resize(np, 3);
  for (long i = 0; i < np; ++i)
    for (int d = 0; d < 3; ++d) m.V(i, d) = points[size_t(3 * i + d)];
  std::vector<std::array<int, 8>> hexes;
  size_t at = 0;
  for (long c = 0; c < nc; ++c) {
    size_t begin, n;
    const std::vector<double>* ids;
    if (new_layout) {
      begin = size_t(offsets[size_t(c)]);
      n = size_t(offsets[size_t(c + 1)] - offsets[size_t(c)]);
      if (offsets[size_t(c + 1)] > double(conn.size()) || offsets[size_t(c + 1)] < offsets[size_t(c)])
        throw InputError(path, "legacy VTK: bad offsets");
      ids = &conn;
    } else {
      if (at >= cells.size()) throw InputError(path, "legacy VTK: CELLS list shorter than announced");
      n = size_t(cells[at]);
      begin = at + 1;
      at = begin + n;
      if (at > cells.size()) throw InputError(path, "legacy VTK: CELLS list shorter than announced");
      ids = &cells;
    }
    const int type = int(types[size_t(c)]);
    if (type == 12) {
      if (n != 8) throw InputError(path, "legacy VTK: hexahedron " + std::to_string(c) + " has " + std::to_string(n) + " nodes");
      std::array<int, 8> h;
      for (int k = 0; k < 8; ++k) h[size_t(k)] = int((*ids)[begin + size_t(k)]);
      hexes.push_back(h);
    } else if (type == 1 || type == 2 || type == 3 || type == 4 || type == 5 || type == 6 || type == 7 || type == 8 ||
               type == 9) {
      continue;  // points, lines, faces: boundary annotations
    } else {
      throw InputError(path, "legacy VTK: cell " + std::to_string(c) + " has VTK type " + std::to_string(type) +
                                 " (only all-hex meshes can be read)");
    }
  }
  m.H.resize(Eigen::Index(hexes.size()), 8);
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int k = 0; k < 8; ++k) m.H(Eigen::Index(h), k) = hexes[h][size_t(k)];
  return m;
}

}  // namespace hexsweep::detail
