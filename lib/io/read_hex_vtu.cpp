// VTK XML UnstructuredGrid (.vtu) hex reader with pugixml. Handles what VTK,
// ParaView and meshio write: DataArrays in "ascii", inline "binary" (base64)
// or "appended" (raw or base64) format, header_type UInt32/UInt64, optionally
// zlib-compressed (vtkZLibDataCompressor). Reference: "VTK File Formats", XML.
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <pugixml.hpp>
#include <sstream>

#include "io/hex_readers.h"
#include "mesh/error.h"

namespace hexsweep::detail {
namespace {

struct Context {
  const std::string& path;
  bool big_endian = false;
  int header_size = 4;       // bytes of one header integer
  bool compressed = false;
  std::string appended;      // decoded bytes after '_' (raw), or the base64 text
  bool appended_base64 = false;
};

int value_size(const Context& c, const std::string& type) {
  if (type == "Int8" || type == "UInt8") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
  throw InputError(c.path, "VTU: unknown DataArray type '" + type + "'");
}

double decode_value(const Context& c, const unsigned char* p, const std::string& type) {
  unsigned char b[8];
  const int n = value_size(c, type);
  for (int k = 0; k < n; ++k) b[k] = c.big_endian ? p[n - 1 - k] : p[k];
  auto as = [&](auto v) {
    std::memcpy(&v, b, sizeof v);
    return double(v);
  };
  if (type == "Float32") return as(float());
  if (type == "Float64") return as(double());
  if (type == "Int8") return as(std::int8_t());
  if (type == "UInt8") return as(std::uint8_t());
  if (type == "Int16") return as(std::int16_t());
  if (type == "UInt16") return as(std::uint16_t());
  if (type == "Int32") return as(std::int32_t());
  if (type == "UInt32") return as(std::uint32_t());
  if (type == "Int64") return as(std::int64_t());
  return as(std::uint64_t());
}

std::uint64_t header_int(const Context& c, const std::string& bytes, size_t index) {
  const size_t at = index * size_t(c.header_size);
  if (bytes.size() < at + size_t(c.header_size)) throw InputError(c.path, "VTU: truncated binary header");
  return std::uint64_t(decode_value(c, reinterpret_cast<const unsigned char*>(bytes.data() + at),
                                    c.header_size == 4 ? "UInt32" : "UInt64"));
}

int b64_value(char ch) {
  if (ch >= 'A' && ch <= 'Z') return ch - 'A';
  if (ch >= 'a' && ch <= 'z') return ch - 'a' + 26;
  if (ch >= '0' && ch <= '9') return ch - '0' + 52;
  if (ch == '+') return 62;
  if (ch == '/') return 63;
  return -1;
}

// Decodes base64 (whitespace ignored); '=' ends a group. Throws on bad characters.
std::string b64_decode(const Context& c, const std::string& s) {
  std::string out;
  unsigned acc = 0;
  int bits = 0;
  for (char ch : s) {
    if (std::isspace(static_cast<unsigned char>(ch))) continue;
    if (ch == '=') {
      acc = 0, bits = 0;  // padding: drop partial bits (a new group may follow)
      continue;
    }
    const int v = b64_value(ch);
    if (v < 0) throw InputError(c.path, "VTU: invalid base64 data");
    acc = (acc << 6) | unsigned(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(char((acc >> bits) & 0xff));
    }
  }
  return out;
}

std::string strip(const std::string& s) {
  std::string o;
  for (char ch : s)
    if (!std::isspace(static_cast<unsigned char>(ch))) o.push_back(ch);
  return o;
}

std::string inflate_block(const Context& c, const std::string& in, size_t expected) {
  std::string out(expected, '\0');
  uLongf len = uLongf(expected);
  if (uncompress(reinterpret_cast<Bytef*>(&out[0]), &len, reinterpret_cast<const Bytef*>(in.data()), uLong(in.size())) != Z_OK ||
      len != expected)
    throw InputError(c.path, "VTU: corrupt zlib-compressed data");
  return out;
}

// Header + payload bytes of one binary array -> its uncompressed payload.
// `raw` holds the bytes from the array's start on (may extend beyond it).
std::string payload_from_raw(const Context& c, const std::string& raw) {
  if (!c.compressed) {
    const std::uint64_t n = header_int(c, raw, 0);
    if (raw.size() < size_t(c.header_size) + n) throw InputError(c.path, "VTU: truncated binary data array");
    return raw.substr(size_t(c.header_size), n);
  }
  const std::uint64_t blocks = header_int(c, raw, 0), block = header_int(c, raw, 1), last = header_int(c, raw, 2);
  size_t at = size_t(c.header_size) * size_t(3 + blocks);
  std::string out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = header_int(c, raw, 3 + b);
    if (raw.size() < at + csize) throw InputError(c.path, "VTU: truncated compressed data array");
    out += inflate_block(c, raw.substr(at, csize), size_t(b + 1 == blocks && last ? last : block));
    at += csize;
  }
  return out;
}

// Base64 text of one binary array -> its payload. VTK encodes the header and
// the data as two base64 streams, meshio may encode them as one: try both.
std::string payload_from_base64(const Context& c, const std::string& text) {
  const std::string s = strip(text);
  try {
    return payload_from_raw(c, b64_decode(c, s));  // one stream (or padding-separated: also decodes right)
  } catch (const InputError&) {
  }
  // Two streams: the header's base64 length follows from its byte length.
  auto chars = [](size_t bytes) { return (bytes + 2) / 3 * 4; };
  const std::string first = b64_decode(c, s.substr(0, chars(size_t(c.header_size) * (c.compressed ? 3 : 1))));
  size_t header_bytes = size_t(c.header_size);
  if (c.compressed) header_bytes *= size_t(3 + header_int(c, first, 0));
  const std::string header = b64_decode(c, s.substr(0, chars(header_bytes)));
  return payload_from_raw(c, header.substr(0, header_bytes) + b64_decode(c, s.substr(std::min(s.size(), chars(header_bytes)))));
}

std::vector<double> read_array(const Context& c, const pugi::xml_node& a, const std::string& what) {
  const std::string type = a.attribute("type").as_string();
  const std::string format = a.attribute("format").as_string("ascii");
  std::vector<double> out;
  if (format == "ascii") {
    std::istringstream in(a.child_value());
    std::string tok;
    while (in >> tok) {
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end) throw InputError(c.path, "VTU " + what + ": '" + tok + "' is not a number");
      out.push_back(v);
    }
    return out;
  }
  std::string bytes;
  if (format == "binary") {
    bytes = payload_from_base64(c, a.child_value());
  } else if (format == "appended") {
    const size_t off = size_t(a.attribute("offset").as_ullong(0));
    if (off >= c.appended.size()) throw InputError(c.path, "VTU " + what + ": appended offset beyond the data (truncated?)");
    bytes = c.appended_base64 ? payload_from_base64(c, c.appended.substr(off)) : payload_from_raw(c, c.appended.substr(off));
  } else {
    throw InputError(c.path, "VTU " + what + ": unknown DataArray format '" + format + "'");
  }
  const int size = value_size(c, type);
  if (bytes.size() % size_t(size) != 0) throw InputError(c.path, "VTU " + what + ": data size is not a multiple of " + type);
  out.resize(bytes.size() / size_t(size));
  for (size_t i = 0; i < out.size(); ++i)
    out[i] = decode_value(c, reinterpret_cast<const unsigned char*>(bytes.data() + i * size_t(size)), type);
  return out;
}

pugi::xml_node named_array(const pugi::xml_node& parent, const char* name) {
  for (pugi::xml_node a : parent.children("DataArray"))
    if (std::string(a.attribute("Name").as_string()) == name) return a;
  return {};
}

}  // namespace

HexMesh read_hex_vtu(const std::string& path, const std::string& text_in) {
  Context c{path, false, 4, false, {}, false};
  std::string text = text_in;
  // Raw appended data is not XML: cut it out before parsing.
  const size_t app = text.find("<AppendedData");
  if (app != std::string::npos) {
    const size_t gt = text.find('>', app);
    const size_t us = gt == std::string::npos ? gt : text.find('_', gt);
    const size_t close = text.rfind("</AppendedData>");
    if (us == std::string::npos || close == std::string::npos || close < us)
      throw InputError(path, "VTU: truncated AppendedData section");
    const std::string tag = text.substr(app, gt - app);
    c.appended_base64 = tag.find("\"base64\"") != std::string::npos;
    c.appended = text.substr(us + 1, close - us - 1);
    if (!c.appended_base64) {
      // VTK ends the raw block with "\n  "; harmless, offsets count from '_'.
    }
    text = text.substr(0, gt + 1) + "</AppendedData>" + text.substr(close + 15);
  }
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_string(text.c_str());
  if (!ok) throw InputError(path, std::string("not a valid VTK XML file (") + ok.description() + ")");
  const pugi::xml_node root = doc.child("VTKFile");
  if (!root) throw InputError(path, "not a VTK XML file (no VTKFile element)");
  if (std::string(root.attribute("type").as_string()) != "UnstructuredGrid")
    throw InputError(path, "VTK XML file of type '" + std::string(root.attribute("type").as_string()) +
                               "' (expected UnstructuredGrid)");
  c.big_endian = std::string(root.attribute("byte_order").as_string("LittleEndian")) == "BigEndian";
  c.header_size = std::string(root.attribute("header_type").as_string("UInt32")) == "UInt64" ? 8 : 4;
  const std::string compressor = root.attribute("compressor").as_string();
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
    throw InputError(path, "VTU compressor '" + compressor + "' is not supported (use zlib or none)");
  c.compressed = !compressor.empty();

  const pugi::xml_node piece = root.child("UnstructuredGrid").child("Piece");
  if (!piece) throw InputError(path, "VTU: no UnstructuredGrid/Piece element");
  if (piece.next_sibling("Piece")) throw InputError(path, "VTU: several Pieces are not supported");
  const long np = piece.attribute("NumberOfPoints").as_llong(-1), nc = piece.attribute("NumberOfCells").as_llong(-1);
  if (np < 0 || nc < 0) throw InputError(path, "VTU: Piece lacks NumberOfPoints/NumberOfCells");
  const pugi::xml_node pts = piece.child("Points").child("DataArray");
  const pugi::xml_node cells = piece.child("Cells");
  const pugi::xml_node conn_a = named_array(cells, "connectivity"), off_a = named_array(cells, "offsets"),
                       type_a = named_array(cells, "types");
  if (!pts || !conn_a || !off_a || !type_a) throw InputError(path, "VTU: Points or Cells arrays missing");
  const std::vector<double> P = read_array(c, pts, "points"), conn = read_array(c, conn_a, "connectivity"),
                            off = read_array(c, off_a, "offsets"), types = read_array(c, type_a, "types");
  if (long(P.size()) != 3 * np)
    throw InputError(path, "VTU: " + std::to_string(P.size()) + " point coordinates, expected 3 x " + std::to_string(np));
  if (long(off.size()) != nc || long(types.size()) != nc)
    throw InputError(path, "VTU: offsets/types arrays do not have NumberOfCells entries (truncated?)");

  HexMesh m;
  m.V.resize(np, 3);
  for (long i = 0; i < np; ++i)
    for (int d = 0; d < 3; ++d) m.V(i, d) = P[size_t(3 * i + d)];
  std::vector<std::array<int, 8>> hexes;
  double begin = 0;
  for (long i = 0; i < nc; ++i) {
    const double end = off[size_t(i)];
    if (end < begin || end > double(conn.size())) throw InputError(path, "VTU: bad offsets (truncated connectivity?)");
    const int t = int(types[size_t(i)]);
    if (t == 12) {
      if (end - begin != 8) throw InputError(path, "VTU: hexahedron " + std::to_string(i) + " does not have 8 nodes");
      std::array<int, 8> h;
      for (int k = 0; k < 8; ++k) h[size_t(k)] = int(conn[size_t(begin) + size_t(k)]);
      hexes.push_back(h);
    } else if (t < 1 || t > 9) {
      throw InputError(path, "VTU: cell " + std::to_string(i) + " has VTK type " + std::to_string(t) +
                                 " (only all-hex meshes can be read)");
    }
    begin = end;
  }
  m.H.resize(Eigen::Index(hexes.size()), 8);
  for (size_t h = 0; h < hexes.size(); ++h)
    for (int k = 0; k < 8; ++k) m.H(Eigen::Index(h), k) = hexes[h][size_t(k)];
  return m;
}

}  // namespace hexsweep::detail
