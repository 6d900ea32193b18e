// VTK XML reader (see read_vtk_xml.h) with pugixml and zlib.
#include "io/read_vtk_xml.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>
#include <string_view>

#include "mesh/error.h"

namespace hexsweep {
namespace {

struct Context {
  const std::string& path;
  bool big_endian = false;
  int header_size = 4;  // bytes of one header integer
  bool compressed = false;
  std::string_view appended;  // bytes after '_' (raw), or the base64 text
  bool appended_base64 = false;
};

int value_size(const Context& c, const std::string& type) {
  if (type == "Int8" || type == "UInt8") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
  throw InputError(c.path, "VTK XML: unknown DataArray type '" + type + "'");
}

template <class T>
double as(const unsigned char* b) {
  T v;
  std::memcpy(&v, b, sizeof v);
  return double(v);
}

// Decoder of one value of a type, chosen once per array (not per value).
using Decode = double (*)(const unsigned char*);
Decode decoder(const Context& c, const std::string& type) {
  value_size(c, type);  // throws for unknown types
  if (type == "Float32") return as<float>;
  if (type == "Float64") return as<double>;
  if (type == "Int8") return as<std::int8_t>;
  if (type == "UInt8") return as<std::uint8_t>;
  if (type == "Int16") return as<std::int16_t>;
  if (type == "UInt16") return as<std::uint16_t>;
  if (type == "Int32") return as<std::int32_t>;
  if (type == "UInt32") return as<std::uint32_t>;
  if (type == "Int64") return as<std::int64_t>;
  return as<std::uint64_t>;
}

bool host_big_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

std::uint64_t header_int(const Context& c, std::string_view bytes, size_t index) {
  const size_t at = index * size_t(c.header_size);
  if (bytes.size() < at + size_t(c.header_size)) throw InputError(c.path, "VTK XML: truncated binary header");
  unsigned char b[8];
  for (int k = 0; k < c.header_size; ++k)
    b[k] = static_cast<unsigned char>(
        bytes[at + size_t(c.big_endian != host_big_endian() ? c.header_size - 1 - k : k)]);
  return c.header_size == 4 ? std::uint64_t(as<std::uint32_t>(b)) : std::uint64_t(as<std::uint64_t>(b));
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
std::string b64_decode(const Context& c, std::string_view s) {
  std::string out;
  out.reserve(s.size() / 4 * 3 + 3);
  unsigned acc = 0;
  int bits = 0;
  for (char ch : s) {
    if (std::isspace(static_cast<unsigned char>(ch))) continue;
    if (ch == '=') {
      acc = 0, bits = 0;  // padding: drop partial bits (a new group may follow)
      continue;
    }
    const int v = b64_value(ch);
    if (v < 0) throw InputError(c.path, "VTK XML: invalid base64 data");
    acc = (acc << 6) | unsigned(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(char((acc >> bits) & 0xff));
    }
  }
  return out;
}

std::string strip(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char ch : s)
    if (!std::isspace(static_cast<unsigned char>(ch))) o.push_back(ch);
  return o;
}

void inflate_block(const Context& c, std::string_view in, size_t expected, std::string& out) {
  const size_t at = out.size();
  out.resize(at + expected);
  uLongf len = uLongf(expected);
  if (uncompress(reinterpret_cast<Bytef*>(&out[at]), &len, reinterpret_cast<const Bytef*>(in.data()),
                 uLong(in.size())) != Z_OK ||
      len != expected)
    throw InputError(c.path, "VTK XML: corrupt zlib-compressed data");
}

// Header + payload bytes of one binary array -> its uncompressed payload.
// `raw` holds the bytes from the array's start on (may extend beyond it).
std::string payload_from_raw(const Context& c, std::string_view raw) {
  if (!c.compressed) {
    const std::uint64_t n = header_int(c, raw, 0);
    if (raw.size() < size_t(c.header_size) + n)
      throw InputError(c.path, "VTK XML: truncated binary data array");
    return std::string(raw.substr(size_t(c.header_size), n));
  }
  const std::uint64_t blocks = header_int(c, raw, 0), block = header_int(c, raw, 1),
                      last = header_int(c, raw, 2);
  if (blocks > raw.size()) throw InputError(c.path, "VTK XML: truncated compressed data array");
  size_t at = size_t(c.header_size) * size_t(3 + blocks);
  std::string out;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t csize = header_int(c, raw, 3 + b);
    if (raw.size() < at + csize) throw InputError(c.path, "VTK XML: truncated compressed data array");
    const std::uint64_t expect = b + 1 == blocks && last ? last : block;
    if (expect > (std::uint64_t(1) << 40))
      throw InputError(c.path, "VTK XML: implausible compressed block size");
    inflate_block(c, raw.substr(at, csize), size_t(expect), out);
    at += csize;
  }
  return out;
}

// Base64 text of one binary array -> its payload. VTK encodes the header and
// the data as two base64 streams, meshio may encode them as one: try both.
std::string payload_from_base64(const Context& c, std::string_view text) {
  const std::string s = strip(text);
  try {
    return payload_from_raw(c, b64_decode(c, s));  // one stream (or padding-separated: also decodes right)
  } catch (const InputError&) {
  }
  // Two streams: the header's base64 length follows from its byte length.
  auto chars = [](size_t bytes) { return (bytes + 2) / 3 * 4; };
  const std::string first =
      b64_decode(c, std::string_view(s).substr(0, chars(size_t(c.header_size) * (c.compressed ? 3 : 1))));
  size_t header_bytes = size_t(c.header_size);
  if (c.compressed) header_bytes *= size_t(3 + header_int(c, first, 0));
  const std::string header = b64_decode(c, std::string_view(s).substr(0, chars(header_bytes)));
  return payload_from_raw(
      c, header.substr(0, header_bytes) +
             b64_decode(c, std::string_view(s).substr(std::min(s.size(), chars(header_bytes)))));
}

std::vector<double> parse_ascii(const Context& c, const char* text, const std::string& what) {
  std::vector<double> out;
  const char* p = text;
  for (;;) {
    while (*p && std::isspace(static_cast<unsigned char>(*p))) ++p;
    if (!*p) break;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(p, &end);
    if (end == p || (*end && !std::isspace(static_cast<unsigned char>(*end)))) {
      const char* q = p;
      while (*q && !std::isspace(static_cast<unsigned char>(*q))) ++q;
      throw InputError(c.path, "VTK XML " + what + ": '" + std::string(p, q) + "' is not a number");
    }
    out.push_back(v);
    p = end;
  }
  return out;
}

VtkXmlArray read_array(const Context& c, const pugi::xml_node& a, const std::string& section) {
  VtkXmlArray r;
  r.name = a.attribute("Name").as_string();
  r.type = a.attribute("type").as_string();
  r.format = a.attribute("format").as_string("ascii");
  r.components = a.attribute("NumberOfComponents").as_int(1);
  const std::string what = section + (r.name.empty() ? "" : " '" + r.name + "'");
  if (r.components < 1) throw InputError(c.path, "VTK XML " + what + ": NumberOfComponents must be positive");
  const int size = value_size(c, r.type);
  if (r.format == "ascii") {
    r.values = parse_ascii(c, a.child_value(), what);
    // A Float32 array holds floats: the text's values rounded as VTK stores them.
    if (r.type == "Float32")
      for (double& v : r.values) v = double(float(v));
    return r;
  }
  std::string bytes;
  if (r.format == "binary") {
    bytes = payload_from_base64(c, a.child_value());
  } else if (r.format == "appended") {
    const size_t off = size_t(a.attribute("offset").as_ullong(0));
    if (off >= c.appended.size())
      throw InputError(c.path, "VTK XML " + what + ": appended offset beyond the data (truncated?)");
    bytes = c.appended_base64 ? payload_from_base64(c, c.appended.substr(off))
                              : payload_from_raw(c, c.appended.substr(off));
  } else {
    throw InputError(c.path, "VTK XML " + what + ": unknown DataArray format '" + r.format + "'");
  }
  if (bytes.size() % size_t(size) != 0)
    throw InputError(c.path, "VTK XML " + what + ": data size is not a multiple of " + r.type);
  const Decode decode = decoder(c, r.type);
  const bool swap = c.big_endian != host_big_endian();
  r.values.resize(bytes.size() / size_t(size));
  unsigned char b[8];
  for (size_t i = 0; i < r.values.size(); ++i) {
    const unsigned char* p = reinterpret_cast<const unsigned char*>(bytes.data() + i * size_t(size));
    if (swap) {
      for (int k = 0; k < size; ++k) b[k] = p[size - 1 - k];
      p = b;
    }
    r.values[i] = decode(p);
  }
  return r;
}

}  // namespace

const VtkXmlArray* VtkXmlFile::find(const std::string& section, const std::string& name) const {
  const auto s = sections.find(section);
  if (s == sections.end()) return nullptr;
  for (const VtkXmlArray& a : s->second)
    if (section == "Points" || a.name == name) return &a;
  return nullptr;
}

long long VtkXmlFile::count(const std::string& key) const {
  const auto it = counts.find(key);
  return it == counts.end() ? -1 : it->second;
}

VtkXmlFile parse_vtk_xml(const std::string& path, const std::string& text) {
  Context c{path, false, 4, false, {}, false};
  // Raw appended data is not XML: parse the text without it and keep a view.
  std::string xml;
  const std::string* parse = &text;
  const size_t app = text.find("<AppendedData");
  if (app != std::string::npos) {
    const size_t gt = text.find('>', app);
    const size_t us = gt == std::string::npos ? gt : text.find('_', gt);
    const size_t close = text.rfind("</AppendedData>");
    if (us == std::string::npos || close == std::string::npos || close < us)
      throw InputError(path, "VTK XML: truncated AppendedData section");
    const std::string tag = text.substr(app, gt - app);
    c.appended_base64 = tag.find("\"base64\"") != std::string::npos;
    // Offsets count from the byte after '_'; VTK ends the data with "\n  ".
    c.appended = std::string_view(text).substr(us + 1, close - us - 1);
    xml = text.substr(0, gt + 1) + "</AppendedData>" + text.substr(close + 15);
    parse = &xml;
  }
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(parse->data(), parse->size());
  if (!ok) throw InputError(path, std::string("not a valid VTK XML file (") + ok.description() + ")");
  const pugi::xml_node root = doc.child("VTKFile");
  if (!root) throw InputError(path, "not a VTK XML file (no VTKFile element)");
  VtkXmlFile f;
  f.type = root.attribute("type").as_string();
  if (f.type != "UnstructuredGrid" && f.type != "PolyData")
    throw InputError(
        path, "VTK XML data set type '" + f.type + "' is not supported (UnstructuredGrid or PolyData)");
  c.big_endian = std::string(root.attribute("byte_order").as_string("LittleEndian")) == "BigEndian";
  c.header_size = std::string(root.attribute("header_type").as_string("UInt32")) == "UInt64" ? 8 : 4;
  f.compressor = root.attribute("compressor").as_string();
  if (!f.compressor.empty() && f.compressor != "vtkZLibDataCompressor")
    throw InputError(path, "VTK XML compressor '" + f.compressor + "' is not supported (use zlib or none)");
  c.compressed = !f.compressor.empty();

  const pugi::xml_node piece = root.child(f.type.c_str()).child("Piece");
  if (!piece) throw InputError(path, "VTK XML: no " + f.type + "/Piece element");
  if (piece.next_sibling("Piece")) throw InputError(path, "VTK XML: several Pieces are not supported");
  for (const pugi::xml_attribute& a : piece.attributes()) {
    const std::string key = a.name();
    if (key.rfind("NumberOf", 0) != 0) continue;
    const long long n = a.as_llong(-1);
    if (n < 0) throw InputError(path, "VTK XML: Piece attribute " + key + " is not a count");
    f.counts[key] = n;
  }
  for (const pugi::xml_node& s : piece.children()) {
    std::vector<VtkXmlArray>& arrays = f.sections[s.name()];
    for (const pugi::xml_node& a : s.children("DataArray")) arrays.push_back(read_array(c, a, s.name()));
  }
  return f;
}

VtkXmlFile read_vtk_xml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot read file (") + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_vtk_xml(path, ss.str());
}

}  // namespace hexsweep
