#include "iga_export/geopdes_txt.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "iga_export/patch_topology.h"
#include "iga_export/text_scan.h"
#include "iga_export/volume_check.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

using iga::format_double;

void write_row(std::ostream& out, const Eigen::VectorXd& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) out << (i ? " " : "") << format_double(values[i]);
  out << "\n";
}

// Line-oriented reader: mp_geo_read_nurbs reads one record per line and skips
// lines starting with '#'; we also skip blank lines.
class LineReader {
 public:
  LineReader(const std::string& text, const std::string& name) : name_(name) {
    std::size_t start = 0;
    int number = 1;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const bool blank = line.find_first_not_of(" \t") == std::string::npos;
      if (!blank && line[0] != '#') lines_.push_back({line, number});
      start = end + 1;
      ++number;
    }
  }
  bool done() const { return pos_ >= lines_.size(); }
  int line_number() const { return pos_ < lines_.size() ? lines_[pos_].second : (lines_.empty() ? 1 : lines_.back().second); }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(name_, "line " + std::to_string(line_number()) + ": " + problem);
  }
  const std::string& peek(const char* what) const {
    if (done()) fail(std::string("unexpected end of file (expected ") + what + ")");
    return lines_[pos_].first;
  }
  std::string next(const char* what) {
    const std::string s = peek(what);
    ++pos_;
    return s;
  }
  // The tokens of the next line, which must all be numbers; `count` < 0: any count.
  std::vector<double> numbers(const char* what, long long count) {
    const std::string line = peek(what);
    std::vector<double> out;
    std::istringstream in(line);
    std::string tok;
    while (in >> tok) {
      double v = 0;
      if (!iga::parse_double(tok, v)) fail(std::string("expected finite numbers for ") + what + ", found '" + tok.substr(0, 40) + "'");
      out.push_back(v);
    }
    if (count >= 0 && (long long)out.size() != count)
      fail(std::string(what) + ": expected " + std::to_string(count) + " values, found " + std::to_string(out.size()));
    ++pos_;
    return out;
  }
  std::vector<int> integers(const char* what, long long count, long long lo, long long hi) {
    const std::vector<double> v = numbers(what, count);
    std::vector<int> out;
    for (double x : v) {
      if (!(x >= double(lo) && x <= double(hi)) || x != std::floor(x)) {  // range first: casting a huge double is UB
        --pos_;
        fail(std::string(what) + ": value " + format_double(x) + " is not an integer in [" + std::to_string(lo) + ", " +
             std::to_string(hi) + "]");
      }
      out.push_back(int(x));
    }
    return out;
  }
  bool next_is_numeric() const {
    if (done()) return false;
    std::istringstream in(lines_[pos_].first);
    std::string tok;
    bool any = false;
    while (in >> tok) {
      double v;
      if (!iga::parse_double(tok, v)) return false;
      any = true;
    }
    return any;
  }

 private:
  std::vector<std::pair<std::string, int>> lines_;
  std::size_t pos_ = 0;
  std::string name_;
};

}  // namespace

std::array<int, 3> geopdes_orientation(const PatchInterface& f) {
  const auto ta = iga::face_tangents(f.side_a), tb = iga::face_tangents(f.side_b);
  const int flag = f.direction_map[size_t(ta[0])] == tb[0] ? 1 : -1;
  return {flag, f.direction_same[size_t(ta[0])] ? 1 : -1, f.direction_same[size_t(ta[1])] ? 1 : -1};
}

PatchInterface interface_from_geopdes(int patch1, int side1, int patch2, int side2, int flag, int ornt1, int ornt2) {
  PatchInterface f;
  f.patch_a = patch1, f.side_a = side1, f.patch_b = patch2, f.side_b = side2;
  const auto ta = iga::face_tangents(side1), tb = iga::face_tangents(side2);
  const int na = side_direction(side1), nb = side_direction(side2);
  f.direction_map[size_t(na)] = nb;
  f.direction_same[size_t(na)] = side_is_max(side1) != side_is_max(side2);
  f.direction_map[size_t(ta[0])] = flag == 1 ? tb[0] : tb[1];
  f.direction_map[size_t(ta[1])] = flag == 1 ? tb[1] : tb[0];
  f.direction_same[size_t(ta[0])] = ornt1 == 1;
  f.direction_same[size_t(ta[1])] = ornt2 == 1;
  return f;
}

void write_geopdes_txt(std::ostream& out, const Multipatch& mp) {
  out << "# nurbs mesh v.2.1\n#\n# written by hexsweep\n#\n";
  out << "3 3 " << mp.patches.size() << " " << mp.interfaces.size() << " 1\n";
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const SplineVolume& v = mp.patches[p];
    out << "PATCH " << p + 1 << "\n";
    out << v.basis[0].degree << " " << v.basis[1].degree << " " << v.basis[2].degree << "\n";
    out << v.count(0) << " " << v.count(1) << " " << v.count(2) << "\n";
    for (int d = 0; d < 3; ++d)
      write_row(out, Eigen::Map<const Eigen::VectorXd>(v.basis[size_t(d)].knots.data(),
                                                       Eigen::Index(v.basis[size_t(d)].knots.size())));
    const Eigen::VectorXd w = v.rational() ? v.weights : Eigen::VectorXd::Ones(v.control_points.rows());
    for (int c = 0; c < 3; ++c) write_row(out, v.control_points.col(c).cwiseProduct(w));
    write_row(out, w);
  }
  for (size_t i = 0; i < mp.interfaces.size(); ++i) {
    const PatchInterface& f = mp.interfaces[i];
    const auto o = geopdes_orientation(f);
    out << "INTERFACE " << i + 1 << "\n";
    out << f.patch_a + 1 << " " << f.side_a + 1 << "\n";
    out << f.patch_b + 1 << " " << f.side_b + 1 << "\n";
    out << o[0] << " " << o[1] << " " << o[2] << "\n";
  }
  out << "SUBDOMAIN 1\n";
  for (size_t p = 0; p < mp.patches.size(); ++p) out << (p ? " " : "") << p + 1;
  out << "\n";
  for (size_t b = 0; b < mp.boundary.size(); ++b) {
    out << "BOUNDARY " << b + 1 << "\n1\n" << mp.boundary[b].patch + 1 << " " << mp.boundary[b].side + 1 << "\n";
  }
}

void write_geopdes_txt_file(const std::string& path, const Multipatch& mp) {
  iga::check_multipatch_for_output(path, mp);
  write_file_atomically(path, [&](std::ostream& out) { write_geopdes_txt(out, mp); });
}

Multipatch read_geopdes_txt(const std::string& text, const std::string& name) {
  LineReader in(text, name);
  bool v07 = text.compare(0, 18, "# nurbs mesh v.0.7") == 0;
  const std::vector<int> head = in.integers("header (ndim rdim patches interfaces subdomains)", -1, 0, 100000000);
  int ndim = 0, rdim = 3, np = 0, ni = 0, ns = 0;
  if (v07) {
    if (head.size() != 4) in.fail("v.0.7 header needs 4 numbers: ndim patches interfaces subdomains");
    ndim = head[0], rdim = ndim, np = head[1], ni = head[2], ns = head[3];
  } else {
    if (head.size() < 3 || head.size() > 5) in.fail("header needs 3 to 5 numbers: ndim rdim patches [interfaces [subdomains]]");
    ndim = head[0], rdim = head[1], np = head[2];
    if (head.size() >= 4) ni = head[3];
    if (head.size() == 5) ns = head[4];
  }
  if (ndim != 3) throw InputError(name, "only volumes are supported (ndim " + std::to_string(ndim) + ", expected 3)");
  if (rdim < 1 || rdim > 3) throw InputError(name, "rdim " + std::to_string(rdim) + " not in [1, 3]");
  if (np < 1) throw InputError(name, "no patches");
  // Each patch needs at least 7 + rdim lines; reject counts the text cannot hold.
  if ((long long)np > (long long)text.size() || (long long)ni > (long long)text.size())
    throw InputError(name, "patch or interface count larger than the file can hold");
  Multipatch mp;
  for (int p = 0; p < np; ++p) {
    if (!in.next_is_numeric()) in.next("patch name");
    SplineVolume v;
    const std::vector<int> deg = in.integers("degrees", 3, 1, iga::max_degree);
    const std::vector<int> ncp = in.integers("numbers of control points", 3, 1, iga::max_control_points);
    long long total = 1;
    for (int d = 0; d < 3; ++d) {
      v.basis[size_t(d)].degree = deg[size_t(d)];
      if (ncp[size_t(d)] < deg[size_t(d)] + 1) in.fail("fewer control points than degree + 1");
      total *= ncp[size_t(d)];
      if (total > iga::max_control_points) in.fail("too many control points");
    }
    if (total > (long long)text.size()) in.fail("control point count larger than the file can hold");
    for (int d = 0; d < 3; ++d) {
      v.basis[size_t(d)].knots = in.numbers("knot vector", ncp[size_t(d)] + deg[size_t(d)] + 1);
      const std::string problem = iga::knot_vector_problem(v.basis[size_t(d)]);
      if (!problem.empty())
        throw InputError(name, "patch " + std::to_string(p + 1) + " direction " + std::to_string(d + 1) + ": " + problem);
    }
    Eigen::MatrixX3d h = Eigen::MatrixX3d::Zero(total, 3);
    for (int c = 0; c < rdim; ++c) {
      const std::vector<double> row = in.numbers("control point coordinates", total);
      h.col(c) = Eigen::Map<const Eigen::VectorXd>(row.data(), total);
    }
    const std::vector<double> wrow = in.numbers("weights", total);
    Eigen::VectorXd w = Eigen::Map<const Eigen::VectorXd>(wrow.data(), total);
    for (Eigen::Index i = 0; i < total; ++i)
      if (!(w[i] > 0))
        throw InputError(name, "patch " + std::to_string(p + 1) + ": weight " + std::to_string(i + 1) + " is not positive");
    v.control_points = h.array().colwise() / w.array();
    if (!v.control_points.allFinite()) throw InputError(name, "patch " + std::to_string(p + 1) + ": control point overflow");
    if (!(w.array() == 1.0).all()) v.weights = w;
    mp.patches.push_back(std::move(v));
  }
  for (int i = 0; i < ni; ++i) {
    in.next("interface name");
    const std::vector<int> a = in.integers("patch1 side1", 2, 1, std::max(np, 6));
    const std::vector<int> b = in.integers("patch2 side2", 2, 1, std::max(np, 6));
    if (a[1] > 6 || b[1] > 6) throw InputError(name, "interface " + std::to_string(i + 1) + ": side not in 1..6");
    if (a[0] > np || b[0] > np) throw InputError(name, "interface " + std::to_string(i + 1) + ": patch index above " + std::to_string(np));
    const std::vector<int> o = in.integers("flag ornt1 ornt2", 3, -1, 1);
    if (o[0] == 0 || o[1] == 0 || o[2] == 0) in.fail("flag/ornt must be 1 or -1");
    mp.interfaces.push_back(interface_from_geopdes(a[0] - 1, a[1] - 1, b[0] - 1, b[1] - 1, o[0], o[1], o[2]));
  }
  for (int s = 0; s < ns; ++s) {
    in.next("subdomain name");
    in.integers("subdomain patches", -1, 1, np);
  }
  while (!in.done()) {
    in.next("boundary name");
    const int nsides = in.integers("number of boundary sides", 1, 0, 6LL * np)[0];
    for (int k = 0; k < nsides; ++k) {
      const std::vector<int> ps = in.integers("boundary patch side", 2, 1, std::max(np, 6));
      if (ps[1] > 6) throw InputError(name, "boundary side " + std::to_string(ps[1]) + " not in 1..6");
      if (ps[0] > np) throw InputError(name, "boundary patch " + std::to_string(ps[0]) + " above " + std::to_string(np));
      mp.boundary.push_back({ps[0] - 1, ps[1] - 1});
    }
  }
  iga::check_multipatch(name, mp);
  return mp;
}

Multipatch read_geopdes_txt_file(const std::string& path) { return read_geopdes_txt(iga::read_text_file(path), path); }

}  // namespace hexsweep
