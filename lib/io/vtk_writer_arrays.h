#pragma once
// Internal to the VTK XML writers (vtk_writer.cpp, iga_export/vtk_bezier.cpp):
// writes the <DataArray> elements of one file in the chosen encoding and, for
// the binary encodings, the <AppendedData> section that holds their bytes.
//
// Binary layout (VTK File Formats, XML "appended" data, header_type UInt64):
//   raw:  [UInt64 byte count][bytes]
//   zlib: [UInt64 blocks][UInt64 block size][UInt64 last block size]
//         [UInt64 compressed size per block][compressed blocks]
// Blocks are compressed in parallel (TBB); the bytes are the same for any
// thread count. Values are written in the host's byte order, which the file
// declares (byte_order), as VTK does.
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "io/vtk_writer.h"

namespace hexsweep::detail {

class VtkArrayWriter {
 public:
  explicit VtkArrayWriter(VtkEncoding encoding) : encoding_(encoding) {}

  // Attributes of the <VTKFile> element that depend on the encoding
  // (byte_order, header_type, compressor), with a leading space.
  std::string file_attributes() const;
  bool ascii() const { return encoding_ == VtkEncoding::ascii; }

  // One <DataArray> element (indented by `indent` spaces) with the given VTK
  // type name, optional Name (empty: none) and component count. `values` are
  // tuples one after another; ASCII puts `per_line` values on a line.
  void add(std::ostream& xml, int indent, const std::string& name, int components,
           const std::vector<double>& values, int per_line);
  void add(std::ostream& xml, int indent, const std::string& name, int components,
           const std::vector<float>& values, int per_line);
  void add(std::ostream& xml, int indent, const std::string& name, int components,
           const std::vector<std::int32_t>& values, int per_line);
  void add(std::ostream& xml, int indent, const std::string& name, int components,
           const std::vector<std::int64_t>& values, int per_line);
  void add(std::ostream& xml, int indent, const std::string& name, int components,
           const std::vector<std::uint8_t>& values, int per_line);

  // Binary encodings only: one <DataArray> of `elements` values of
  // `element_bytes` each whose bytes `fill(first, count, out)` produces on
  // demand (values first .. first+count-1 into `out`), so the writers encode
  // matrices block by block without a full row-major copy. `fill` may run
  // concurrently on disjoint ranges and must not throw.
  using Fill = std::function<void(std::size_t first, std::size_t count, void* out)>;
  void add_filled(std::ostream& xml, int indent, const char* type, const std::string& name, int components,
                  std::size_t element_bytes, std::size_t elements, const Fill& fill);

  // Writes the <AppendedData> section (nothing for ASCII). Call once, after
  // the closing tag of the data set element and before </VTKFile>.
  void finish(std::ostream& out);

  // One encoded array: its header and its (compressed) blocks, written one
  // after another (never concatenated: a copy of the whole file saved).
  struct Encoded {
    std::string head;
    std::vector<std::string> blocks;
    std::uint64_t size() const;
  };

 private:
  void add_bytes(std::ostream& xml, int indent, const char* type, const std::string& name, int components,
                 const void* data, std::size_t bytes);
  void append(std::ostream& xml, int indent, const char* type, const std::string& name, int components,
              Encoded encoded);
  VtkEncoding encoding_;
  std::vector<Encoded> appended_;  // encoded arrays in file order
  std::uint64_t appended_size_ = 0;
};

// Tuples of an Eigen matrix one row after another (the order VTK stores them).
std::vector<double> row_major(const Eigen::MatrixXd& m);
std::vector<double> row_major(const Eigen::MatrixX3d& m);
// Rounded to the nearest float (Float32 arrays); a non-zero value below the
// smallest float becomes the smallest float of its sign, never 0.
std::vector<float> row_major_float(const Eigen::MatrixXd& m);
// Rounds to Int32; throws InternalError naming `what` for values out of range.
std::vector<std::int32_t> row_major_int32(const Eigen::MatrixXd& m, const std::string& what);

// Ids as Int32 when they all fit (smaller files; VTK reads either), else Int64.
// Writes the array through `w`.
void add_ids(VtkArrayWriter& w, std::ostream& xml, int indent, const char* name,
             const std::vector<std::int64_t>& ids);

// Elements first .. first+n-1 of m's row-major order (element e is
// m(e / cols, e % cols)), each through `convert`, into out[0 .. n-1]: the one
// walk behind the full copies (ASCII) and the block fills (binary).
template <class Matrix, class T, class Convert>
void copy_row_major(const Matrix& m, std::size_t first, std::size_t n, T* out, Convert convert) {
  if (n == 0) return;  // also a matrix without columns
  const std::size_t c = std::size_t(m.cols());
  std::size_t i = first / c, j = first % c;
  for (std::size_t e = 0; e < n; ++e) {
    out[e] = convert(m(Eigen::Index(i), Eigen::Index(j)));
    if (++j == c) j = 0, ++i;
  }
}

// How a matrix is stored: Float64, Float32 (row_major_float) or Int32
// (row_major_int32, which throws InternalError naming `what` before anything
// is encoded).
enum class MatrixAs { float64, float32, int32 };
// A matrix as one <DataArray> of cols() components: in the binary encodings
// converted block by block (the same bytes as the row_major* copies), in ASCII
// through them.
void add_matrix(VtkArrayWriter& w, std::ostream& xml, int indent, const std::string& name,
                const Eigen::MatrixXd& m, MatrixAs as, const std::string& what);
void add_points(VtkArrayWriter& w, std::ostream& xml, int indent, const Eigen::MatrixX3d& points);

}  // namespace hexsweep::detail
