// DataArray encoding for the VTK XML writers (see vtk_writer_arrays.h).
#include "io/vtk_writer_arrays.h"

#include <tbb/parallel_for.h>
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "mesh/error.h"

namespace hexsweep::detail {
namespace {

// Uncompressed bytes per zlib block. VTK's own writer uses 32 KiB; larger
// blocks compress a little better and any size is read back.
constexpr std::size_t kBlockBytes = std::size_t(1) << 18;
// zlib settings per kind of data (measured on the 1.07M-hex hex.vtu and
// patches.vtu, docs/formats.md): ids and labels compress 3-100x; level 1 is
// 1.6-2.6x faster than level 3 and as small on hex.vtu (1 % larger on
// patches.vtu's Bezier connectivity). Doubles compress by only 5-6 % with
// any level; Huffman coding alone gets most of that at 2-3x the speed of level 1.
struct ZlibSetting {
  int level, strategy;
};
constexpr ZlibSetting kIntegerZlib{1, Z_DEFAULT_STRATEGY};
constexpr ZlibSetting kFloatZlib{1, Z_HUFFMAN_ONLY};

// One block with deflate (the zlib format `uncompress` reads), like compress2
// but with a strategy. Compresses into a per-thread scratch buffer of the
// worst-case size and keeps only the exact bytes (no zero-filled bound per block).
void deflate_block(const Bytef* in, std::size_t n, ZlibSetting z, std::string& out) {
  z_stream s{};
  if (deflateInit2(&s, z.level, Z_DEFLATED, 15, 8, z.strategy) != Z_OK)
    throw InternalError("zlib: deflateInit failed");
  thread_local std::vector<Bytef> scratch;
  const std::size_t bound = deflateBound(&s, uLong(n));
  if (scratch.size() < bound) scratch.resize(bound);
  s.next_in = const_cast<Bytef*>(in);
  s.avail_in = uInt(n);
  s.next_out = scratch.data();
  s.avail_out = uInt(bound);
  const int rc = deflate(&s, Z_FINISH);
  const std::size_t len = s.total_out;
  deflateEnd(&s);
  if (rc != Z_STREAM_END) throw InternalError("zlib compression failed");
  out.assign(reinterpret_cast<const char*>(scratch.data()), len);
}

bool host_little_endian() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void append_u64(std::string& s, std::uint64_t v) {
  char b[8];
  std::memcpy(b, &v, 8);
  s.append(b, 8);
}

// Header + (compressed) payload of one array, in the appended-data layout.
// `fill(first, count, out)` gives elements of `element_bytes`; `data`, when
// not null, holds them all contiguously (compressed in place, no copy).
VtkArrayWriter::Encoded encode(const void* data, std::size_t element_bytes, std::size_t elements,
                               const VtkArrayWriter::Fill& fill, bool compress, ZlibSetting z) {
  VtkArrayWriter::Encoded out;
  const std::size_t bytes = element_bytes * elements;
  if (!compress) {
    out.head.resize(8 + bytes);
    const std::uint64_t header = bytes;  // the header is 64-bit whatever size_t is
    std::memcpy(&out.head[0], &header, 8);
    if (data)
      std::memcpy(&out.head[8], data, bytes);
    else if (bytes)
      fill(0, elements, &out.head[8]);
    return out;
  }
  const std::size_t blocks = bytes == 0 ? 0 : (bytes + kBlockBytes - 1) / kBlockBytes;
  out.blocks.resize(blocks);
  tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
    const std::size_t at = b * kBlockBytes, n = std::min(kBlockBytes, bytes - at);
    const Bytef* in = static_cast<const Bytef*>(data) + at;
    if (!data) {
      // kBlockBytes is a multiple of every element size: blocks hold whole elements.
      thread_local std::vector<Bytef> values;
      values.resize(kBlockBytes);
      fill(at / element_bytes, n / element_bytes, values.data());
      in = values.data();
    }
    deflate_block(in, n, z, out.blocks[b]);
  });
  out.head.reserve(8 * (3 + blocks));
  append_u64(out.head, blocks);
  append_u64(out.head, kBlockBytes);
  append_u64(out.head, blocks == 0 ? 0 : bytes - (blocks - 1) * kBlockBytes);
  for (const std::string& p : out.blocks) append_u64(out.head, p.size());
  return out;
}

// The value written for one matrix entry (shared by the copies and the fills).
inline float to_float(double x) {
  float f = static_cast<float>(x);
  // A value below the smallest float keeps its sign (a quality of 1e-50
  // must not read back as 0, i.e. as a degenerate cell).
  if (f == 0.0f && x != 0.0)
    f = x > 0 ? std::numeric_limits<float>::denorm_min() : -std::numeric_limits<float>::denorm_min();
  return f;
}
inline double same(double x) { return x; }
inline std::int32_t to_int32(double x) { return std::int32_t(std::llround(x)); }
inline bool fits_int32(double x) { return std::abs(x) <= double(std::numeric_limits<std::int32_t>::max()); }
void check_int32(const Eigen::MatrixXd& m, const std::string& what) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!fits_int32(m(i, j)))
        throw InternalError(what + ": value " + std::to_string(m(i, j)) + " does not fit an Int32 array");
}

void format(std::string& s, double v) {
  char b[32];
  // Same text as printf("%.17g"): every double round-trips exactly.
  const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 17);
  s.append(b, r.ptr);
}
void format(std::string& s, float v) {
  char b[24];
  // 9 significant digits: every float round-trips exactly (the binary forms' values).
  const auto r = std::to_chars(b, b + sizeof b, v, std::chars_format::general, 9);
  s.append(b, r.ptr);
}
template <class Int>
void format(std::string& s, Int v) {
  char b[24];
  const auto r = std::to_chars(b, b + sizeof b, static_cast<long long>(v));
  s.append(b, r.ptr);
}

template <class T>
void write_ascii(std::ostream& xml, int indent, const std::vector<T>& values, int per_line) {
  const std::string pad(std::size_t(indent + 2), ' ');
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i % std::size_t(per_line) == 0) {
      if (i) {
        line += '\n';
        xml << line;
      }
      line = pad;
    } else {
      line += ' ';
    }
    format(line, values[i]);
  }
  if (!values.empty()) xml << line << '\n';
}

void open_tag(std::ostream& xml, int indent, const char* type, const std::string& name, int components,
              const char* format) {
  xml << std::string(std::size_t(indent), ' ') << "<DataArray type=\"" << type << '"';
  if (!name.empty()) xml << " Name=\"" << name << '"';
  if (components != 1) xml << " NumberOfComponents=\"" << components << '"';
  xml << " format=\"" << format << '"';
}

template <class T>
void add_any(VtkEncoding e, std::ostream& xml, int indent, const char* type, const std::string& name,
             int components, const std::vector<T>& values, int per_line,
             const std::function<void(const void*, std::size_t)>& binary) {
  if (e != VtkEncoding::ascii) return binary(values.data(), values.size() * sizeof(T));
  open_tag(xml, indent, type, name, components, "ascii");
  xml << ">\n";
  write_ascii(xml, indent, values, per_line);
  xml << std::string(std::size_t(indent), ' ') << "</DataArray>\n";
}

}  // namespace

std::string VtkArrayWriter::file_attributes() const {
  std::string s = std::string(" byte_order=\"") + (host_little_endian() ? "LittleEndian" : "BigEndian") +
                  "\" header_type=\"UInt64\"";
  if (encoding_ == VtkEncoding::zlib) s += " compressor=\"vtkZLibDataCompressor\"";
  return s;
}

std::uint64_t VtkArrayWriter::Encoded::size() const {
  std::uint64_t n = head.size();
  for (const std::string& b : blocks) n += b.size();
  return n;
}

void VtkArrayWriter::append(std::ostream& xml, int indent, const char* type, const std::string& name,
                            int components, Encoded encoded) {
  open_tag(xml, indent, type, name, components, "appended");
  xml << " offset=\"" << appended_size_ << "\"/>\n";
  appended_size_ += encoded.size();
  appended_.push_back(std::move(encoded));
}

namespace {
ZlibSetting zlib_setting(const char* type) {
  return std::string(type).rfind("Float", 0) == 0 ? kFloatZlib : kIntegerZlib;
}
}  // namespace

void VtkArrayWriter::add_bytes(std::ostream& xml, int indent, const char* type, const std::string& name,
                               int components, const void* data, std::size_t bytes) {
  append(xml, indent, type, name, components,
         encode(data, 1, bytes, {}, encoding_ == VtkEncoding::zlib, zlib_setting(type)));
}

void VtkArrayWriter::add_filled(std::ostream& xml, int indent, const char* type, const std::string& name,
                                int components, std::size_t element_bytes, std::size_t elements,
                                const Fill& fill) {
  if (encoding_ == VtkEncoding::ascii) throw InternalError("VtkArrayWriter::add_filled: ASCII encoding");
  append(xml, indent, type, name, components,
         encode(nullptr, element_bytes, elements, fill, encoding_ == VtkEncoding::zlib, zlib_setting(type)));
}

#define HEXSWEEP_ADD(T, TYPE)                                                                             \
  void VtkArrayWriter::add(std::ostream& xml, int indent, const std::string& name, int components,        \
                           const std::vector<T>& values, int per_line) {                                  \
    add_any(encoding_, xml, indent, TYPE, name, components, values, per_line,                             \
            [&](const void* d, std::size_t n) { add_bytes(xml, indent, TYPE, name, components, d, n); }); \
  }
HEXSWEEP_ADD(double, "Float64")
HEXSWEEP_ADD(float, "Float32")
HEXSWEEP_ADD(std::int32_t, "Int32")
HEXSWEEP_ADD(std::int64_t, "Int64")
HEXSWEEP_ADD(std::uint8_t, "UInt8")
#undef HEXSWEEP_ADD

void VtkArrayWriter::finish(std::ostream& out) {
  if (encoding_ == VtkEncoding::ascii) return;
  out << "  <AppendedData encoding=\"raw\">\n   _";
  for (Encoded& a : appended_) {
    out.write(a.head.data(), std::streamsize(a.head.size()));
    for (std::string& b : a.blocks) {
      out.write(b.data(), std::streamsize(b.size()));
      std::string().swap(b);
    }
    a = Encoded();
  }
  out << "\n  </AppendedData>\n";
  appended_.clear();
}

std::vector<double> row_major(const Eigen::MatrixXd& m) {
  std::vector<double> v(std::size_t(m.size()));
  copy_row_major(m, 0, v.size(), v.data(), same);
  return v;
}

std::vector<double> row_major(const Eigen::MatrixX3d& m) {
  std::vector<double> v(std::size_t(m.size()));
  copy_row_major(m, 0, v.size(), v.data(), same);
  return v;
}

std::vector<float> row_major_float(const Eigen::MatrixXd& m) {
  std::vector<float> v(std::size_t(m.size()));
  copy_row_major(m, 0, v.size(), v.data(), to_float);
  return v;
}

std::vector<std::int32_t> row_major_int32(const Eigen::MatrixXd& m, const std::string& what) {
  std::vector<std::int32_t> v(std::size_t(m.size()));
  copy_row_major(m, 0, v.size(), v.data(), [&what](double x) {
    if (!fits_int32(x))
      throw InternalError(what + ": value " + std::to_string(x) + " does not fit an Int32 array");
    return to_int32(x);
  });
  return v;
}

void add_ids(VtkArrayWriter& w, std::ostream& xml, int indent, const char* name,
             const std::vector<std::int64_t>& ids) {
  const bool small = std::all_of(ids.begin(), ids.end(), [](std::int64_t i) {
    return i >= 0 && i <= std::int64_t(std::numeric_limits<std::int32_t>::max());
  });
  if (!small || w.ascii()) return w.add(xml, indent, name, 1, ids, 16);
  w.add_filled(xml, indent, "Int32", name, 1, 4, ids.size(),
               [&](std::size_t first, std::size_t n, void* out) {
                 auto* o = static_cast<std::int32_t*>(out);
                 for (std::size_t i = 0; i < n; ++i) o[i] = std::int32_t(ids[first + i]);
               });
}

void add_matrix(VtkArrayWriter& w, std::ostream& xml, int indent, const std::string& name,
                const Eigen::MatrixXd& m, MatrixAs as, const std::string& what) {
  const int nc = int(m.cols());
  if (w.ascii()) {
    if (as == MatrixAs::int32) return w.add(xml, indent, name, nc, row_major_int32(m, what), nc);
    if (as == MatrixAs::float32) return w.add(xml, indent, name, nc, row_major_float(m), nc);
    return w.add(xml, indent, name, nc, row_major(m), nc);
  }
  if (as == MatrixAs::int32) check_int32(m, what);
  auto fill = [&m, as](std::size_t first, std::size_t n, void* out) {
    if (as == MatrixAs::int32)
      copy_row_major(m, first, n, static_cast<std::int32_t*>(out), to_int32);
    else if (as == MatrixAs::float32)
      copy_row_major(m, first, n, static_cast<float*>(out), to_float);
    else
      copy_row_major(m, first, n, static_cast<double*>(out), same);
  };
  const char* type = as == MatrixAs::int32 ? "Int32" : as == MatrixAs::float32 ? "Float32" : "Float64";
  const std::size_t bytes = as == MatrixAs::float64 ? 8 : 4;
  if (nc == 1 && as == MatrixAs::float64)  // one column: already in file order
    return w.add_filled(
        xml, indent, type, name, nc, 8, std::size_t(m.size()),
        [&m](std::size_t first, std::size_t n, void* out) { std::memcpy(out, m.data() + first, n * 8); });
  w.add_filled(xml, indent, type, name, nc, bytes, std::size_t(m.size()), fill);
}

void add_points(VtkArrayWriter& w, std::ostream& xml, int indent, const Eigen::MatrixX3d& P) {
  if (w.ascii()) return w.add(xml, indent, "", 3, row_major(P), 3);
  w.add_filled(xml, indent, "Float64", "", 3, 8, std::size_t(P.size()),
               [&P](std::size_t first, std::size_t n, void* out) {
                 copy_row_major(P, first, n, static_cast<double*>(out), same);
               });
}

}  // namespace hexsweep::detail
