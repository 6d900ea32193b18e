#include "iga_export/gismo_xml.h"

#include <pugixml.hpp>

#include <cstring>
#include <map>
#include <sstream>

#include "iga_export/patch_topology.h"
#include "iga_export/text_scan.h"
#include "iga_export/volume_check.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

using iga::format_double;

std::string number_list(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + format_double(v[i]);
  return s;
}

void add_tensor_basis(pugi::xml_node parent, const SplineVolume& v) {
  pugi::xml_node tb = parent.append_child("Basis");
  tb.append_attribute("type") = "TensorBSplineBasis3";
  for (int d = 0; d < 3; ++d) {
    pugi::xml_node b = tb.append_child("Basis");
    b.append_attribute("type") = "BSplineBasis";
    b.append_attribute("index") = d;
    pugi::xml_node kv = b.append_child("KnotVector");
    kv.append_attribute("degree") = v.basis[size_t(d)].degree;
    kv.append_child(pugi::node_pcdata).set_value(number_list(v.basis[size_t(d)].knots).c_str());
  }
}

std::string rows_text(const Eigen::MatrixX3d& P) {
  std::string s = "\n";
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    s += format_double(P(i, 0)) + " " + format_double(P(i, 1)) + " " + format_double(P(i, 2)) + "\n";
  return s;
}

// ---- reading ----

[[noreturn]] void fail(const std::string& name, const std::string& problem) { throw InputError(name, problem); }

std::vector<double> parse_numbers(const std::string& name, const char* text, const std::string& what) {
  iga::TextScanner scan(text ? text : "", name, 0);
  std::vector<double> out;
  out.reserve(scan.remaining());
  while (!scan.done()) {
    double v = 0;
    const std::string tok = scan.next(what.c_str());
    if (!iga::parse_double(tok, v)) fail(name, what + ": '" + tok.substr(0, 40) + "' is not a finite number");
    out.push_back(v);
  }
  return out;
}

std::vector<long long> parse_integers(const std::string& name, const char* text, const std::string& what) {
  iga::TextScanner scan(text ? text : "", name, 0);
  std::vector<long long> out;
  while (!scan.done()) {
    long long v = 0;
    const std::string tok = scan.next(what.c_str());
    if (!iga::parse_int(tok, v)) fail(name, what + ": '" + tok.substr(0, 40) + "' is not an integer");
    out.push_back(v);
  }
  return out;
}

void check_format_attribute(const std::string& name, pugi::xml_node node, const std::string& what) {
  const pugi::xml_attribute f = node.attribute("format");
  if (f && std::strcmp(f.value(), "ascii") != 0)
    fail(name, what + ": format '" + std::string(f.value()).substr(0, 40) + "' is not supported (ascii only)");
}

KnotVector read_knot_vector(const std::string& name, pugi::xml_node basis, const std::string& what) {
  const std::string type = basis.attribute("type").value();
  if (type != "BSplineBasis") fail(name, what + ": basis type '" + type.substr(0, 40) + "' is not BSplineBasis");
  pugi::xml_node kvn = basis.child("KnotVector");
  if (!kvn) fail(name, what + ": missing KnotVector");
  if (kvn.attribute("mode")) fail(name, what + ": KnotVector mode attribute is not supported (give the knots)");
  check_format_attribute(name, kvn, what);
  KnotVector kv;
  const pugi::xml_attribute deg = kvn.attribute("degree");
  long long p = 0;
  if (!deg || !iga::parse_int(deg.value(), p) || p < 1 || p > iga::max_degree)
    fail(name, what + ": KnotVector needs a degree attribute in [1, " + std::to_string(iga::max_degree) + "]");
  kv.degree = int(p);
  kv.knots = parse_numbers(name, kvn.child_value(), what + " knots");
  const std::string problem = iga::knot_vector_problem(kv);
  if (!problem.empty()) fail(name, what + ": " + problem);
  return kv;
}

SplineVolume read_geometry(const std::string& name, pugi::xml_node g, const std::string& what) {
  const std::string type = g.attribute("type").value();
  SplineVolume v;
  pugi::xml_node tensor;
  pugi::xml_node weights;
  pugi::xml_node outer = g.child("Basis");
  if (!outer) fail(name, what + ": missing Basis");
  if (type == "TensorBSpline3") {
    if (std::string(outer.attribute("type").value()) != "TensorBSplineBasis3")
      fail(name, what + ": TensorBSpline3 needs a TensorBSplineBasis3 basis");
    tensor = outer;
  } else if (type == "TensorNurbs3") {
    if (std::string(outer.attribute("type").value()) != "TensorNurbsBasis3")
      fail(name, what + ": TensorNurbs3 needs a TensorNurbsBasis3 basis");
    tensor = outer.child("Basis");
    weights = outer.child("weights");
    if (!tensor || std::string(tensor.attribute("type").value()) != "TensorBSplineBasis3")
      fail(name, what + ": TensorNurbsBasis3 needs an inner TensorBSplineBasis3");
    if (!weights) fail(name, what + ": TensorNurbsBasis3 needs weights");
  } else {
    fail(name, what + ": geometry type '" + type.substr(0, 40) + "' is not TensorBSpline3 or TensorNurbs3");
  }
  bool seen[3] = {false, false, false};
  int order = 0;
  for (pugi::xml_node b = tensor.child("Basis"); b; b = b.next_sibling("Basis"), ++order) {
    long long index = order;
    const pugi::xml_attribute ia = b.attribute("index");
    if (ia && !iga::parse_int(ia.value(), index)) fail(name, what + ": bad basis index");
    if (index < 0 || index > 2 || seen[index]) fail(name, what + ": basis index out of range or repeated");
    seen[index] = true;
    v.basis[size_t(index)] = read_knot_vector(name, b, what + " basis " + std::to_string(index));
  }
  if (!seen[0] || !seen[1] || !seen[2]) fail(name, what + ": needs three univariate bases");
  long long total = 1;
  for (int d = 0; d < 3; ++d) {
    total *= v.count(d);
    if (total > iga::max_control_points) fail(name, what + ": too many control points");
  }
  pugi::xml_node coefs = g.child("coefs");
  if (!coefs) fail(name, what + ": missing coefs");
  check_format_attribute(name, coefs, what + " coefs");
  if (coefs.attribute("order")) fail(name, what + ": coefs order attribute is not supported");
  const pugi::xml_attribute gd = coefs.attribute("geoDim");
  if (gd && std::strcmp(gd.value(), "3") != 0) fail(name, what + ": geoDim must be 3");
  const std::vector<double> c = parse_numbers(name, coefs.child_value(), what + " coefs");
  if ((long long)c.size() != 3 * total)
    fail(name, what + ": knot vectors need " + std::to_string(total) + " control points (" + std::to_string(3 * total) +
                   " numbers), coefs has " + std::to_string(c.size()) + " numbers");
  v.control_points = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(c.data(), total, 3);
  if (weights) {
    check_format_attribute(name, weights, what + " weights");
    const std::vector<double> w = parse_numbers(name, weights.child_value(), what + " weights");
    if ((long long)w.size() != total)
      fail(name, what + ": knot vectors need " + std::to_string(total) + " weights, found " + std::to_string(w.size()));
    v.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), total);
  }
  const std::string problem = iga::volume_problem(v);
  if (!problem.empty()) fail(name, what + ": " + problem);
  return v;
}

}  // namespace

std::string gismo_xml_string(const Multipatch& mp) {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node root = doc.append_child("xml");
  root.append_child(pugi::node_comment).set_value(" written by hexsweep: multipatch NURBS volume ");
  const int n = int(mp.patches.size());
  for (int p = 0; p < n; ++p) {
    const SplineVolume& v = mp.patches[size_t(p)];
    pugi::xml_node g = root.append_child("Geometry");
    g.append_attribute("type") = v.rational() ? "TensorNurbs3" : "TensorBSpline3";
    g.append_attribute("id") = p;
    if (v.rational()) {
      pugi::xml_node nb = g.append_child("Basis");
      nb.append_attribute("type") = "TensorNurbsBasis3";
      add_tensor_basis(nb, v);
      std::vector<double> w(v.weights.data(), v.weights.data() + v.weights.size());
      nb.append_child("weights").append_child(pugi::node_pcdata).set_value(number_list(w).c_str());
    } else {
      add_tensor_basis(g, v);
    }
    pugi::xml_node c = g.append_child("coefs");
    c.append_attribute("geoDim") = 3;
    c.append_child(pugi::node_pcdata).set_value(rows_text(v.control_points).c_str());
  }
  pugi::xml_node m = root.append_child("MultiPatch");
  m.append_attribute("parDim") = 3;
  m.append_attribute("id") = n;
  pugi::xml_node patches = m.append_child("patches");
  patches.append_attribute("type") = "id_range";
  patches.append_child(pugi::node_pcdata).set_value(("0 " + std::to_string(n - 1)).c_str());
  if (!mp.interfaces.empty()) {
    std::ostringstream s;
    s << "\n";
    for (const PatchInterface& f : mp.interfaces) {
      s << f.patch_a << " " << f.side_a + 1 << " " << f.patch_b << " " << f.side_b + 1;
      for (int d = 0; d < 3; ++d) s << " " << f.direction_map[size_t(d)];
      for (int d = 0; d < 3; ++d) s << " " << (f.direction_same[size_t(d)] ? 1 : 0);
      s << "\n";
    }
    m.append_child("interfaces").append_child(pugi::node_pcdata).set_value(s.str().c_str());
  }
  if (!mp.boundary.empty()) {
    std::ostringstream s;
    s << "\n";
    for (const PatchBoundary& b : mp.boundary) s << b.patch << " " << b.side + 1 << "\n";
    m.append_child("boundary").append_child(pugi::node_pcdata).set_value(s.str().c_str());
  }
  std::ostringstream out;
  doc.save(out, " ", pugi::format_indent, pugi::encoding_utf8);
  return out.str();
}

void write_gismo_xml_file(const std::string& path, const Multipatch& mp) {
  iga::check_multipatch_for_output(path, mp);
  const std::string text = gismo_xml_string(mp);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

Multipatch read_gismo_xml(const std::string& text, const std::string& name) {
  pugi::xml_document doc;
  // No parse_pi/declaration requirement: G+Smo's own fichera.xml puts a comment
  // before the declaration, which pugixml accepts with parse_declaration off.
  const pugi::xml_parse_result r = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!r) fail(name, std::string("malformed XML at byte ") + std::to_string(r.offset) + ": " + r.description());
  pugi::xml_node root = doc.child("xml");
  if (!root) fail(name, "no <xml> root element");
  // Geometries by id (document order for those without id).
  std::map<long long, pugi::xml_node> by_id;
  std::vector<pugi::xml_node> in_order;
  for (pugi::xml_node g = root.child("Geometry"); g; g = g.next_sibling("Geometry")) {
    const std::string type = g.attribute("type").value();
    if (type != "TensorBSpline3" && type != "TensorNurbs3") continue;
    in_order.push_back(g);
    const pugi::xml_attribute ida = g.attribute("id");
    if (ida) {
      long long id = 0;
      if (!iga::parse_int(ida.value(), id)) fail(name, "Geometry id '" + std::string(ida.value()).substr(0, 40) + "' is not an integer");
      if (!by_id.emplace(id, g).second) fail(name, "Geometry id " + std::to_string(id) + " used twice");
    }
  }
  Multipatch mp;
  pugi::xml_node m = root.child("MultiPatch");
  if (!m) {
    if (in_order.empty()) fail(name, "no TensorBSpline3/TensorNurbs3 geometry and no MultiPatch");
    for (size_t i = 0; i < in_order.size(); ++i)
      mp.patches.push_back(read_geometry(name, in_order[i], "Geometry " + std::to_string(i)));
    iga::check_multipatch(name, mp);
    return mp;
  }
  const pugi::xml_attribute pd = m.attribute("parDim");
  if (pd && std::strcmp(pd.value(), "3") != 0) fail(name, "MultiPatch parDim must be 3");
  pugi::xml_node pn = m.child("patches");
  if (!pn) fail(name, "MultiPatch without patches");
  const std::string ptype = pn.attribute("type").value();
  const std::vector<long long> pv = parse_integers(name, pn.child_value(), "patches");
  std::vector<long long> ids;
  if (ptype == "id_range") {
    if (pv.size() != 2 || pv[1] < pv[0]) fail(name, "patches id_range needs two increasing ids");
    if (pv[1] - pv[0] >= (long long)by_id.size()) fail(name, "patches id_range names more geometries than the file has");
    for (long long id = pv[0]; id <= pv[1]; ++id) ids.push_back(id);
  } else if (ptype == "id_index") {
    ids = pv;
  } else {
    fail(name, "patches type '" + ptype.substr(0, 40) + "' is not id_range or id_index");
  }
  std::map<long long, int> index_of;
  for (long long id : ids) {
    const auto it = by_id.find(id);
    if (it == by_id.end()) fail(name, "MultiPatch names geometry id " + std::to_string(id) + ", which is not in the file");
    if (!index_of.emplace(id, int(mp.patches.size())).second) fail(name, "MultiPatch lists geometry id " + std::to_string(id) + " twice");
    mp.patches.push_back(read_geometry(name, it->second, "Geometry id " + std::to_string(id)));
  }
  auto patch_index = [&](long long id, const std::string& what) {
    const auto it = index_of.find(id);
    if (it == index_of.end()) fail(name, what + ": patch id " + std::to_string(id) + " is not in the MultiPatch");
    return it->second;
  };
  for (pugi::xml_node in = m.child("interfaces"); in; in = in.next_sibling("interfaces")) {
    const std::vector<long long> v = parse_integers(name, in.child_value(), "interfaces");
    if (v.size() % 10 != 0) fail(name, "interfaces: " + std::to_string(v.size()) + " numbers, not a multiple of 10");
    for (size_t r = 0; r < v.size(); r += 10) {
      const std::string what = "interface record " + std::to_string(r / 10 + 1);
      PatchInterface f;
      f.patch_a = patch_index(v[r], what);
      f.patch_b = patch_index(v[r + 2], what);
      if (v[r + 1] < 1 || v[r + 1] > 6 || v[r + 3] < 1 || v[r + 3] > 6) fail(name, what + ": side not in 1..6");
      f.side_a = int(v[r + 1]) - 1;
      f.side_b = int(v[r + 3]) - 1;
      for (int d = 0; d < 3; ++d) {
        if (v[r + 4 + d] < 0 || v[r + 4 + d] > 2) fail(name, what + ": direction map entry not in 0..2");
        if (v[r + 7 + d] != 0 && v[r + 7 + d] != 1) fail(name, what + ": orientation entry not 0 or 1");
        f.direction_map[size_t(d)] = int(v[r + 4 + d]);
        f.direction_same[size_t(d)] = v[r + 7 + d] == 1;
      }
      // Like G+Smo, derive the normal entry from the sides.
      const int na = side_direction(f.side_a);
      f.direction_same[size_t(na)] = side_is_max(f.side_a) != side_is_max(f.side_b);
      bool duplicate = false;
      for (const PatchInterface& g : mp.interfaces)
        duplicate |= (g.patch_a == f.patch_a && g.side_a == f.side_a && g.patch_b == f.patch_b && g.side_b == f.side_b) ||
                     (g.patch_a == f.patch_b && g.side_a == f.side_b && g.patch_b == f.patch_a && g.side_b == f.side_a);
      if (!duplicate) mp.interfaces.push_back(f);
    }
  }
  for (pugi::xml_node bn = m.child("boundary"); bn; bn = bn.next_sibling("boundary")) {
    const std::vector<long long> v = parse_integers(name, bn.child_value(), "boundary");
    if (v.size() % 2 != 0) fail(name, "boundary: odd number of entries");
    for (size_t r = 0; r < v.size(); r += 2) {
      const std::string what = "boundary record " + std::to_string(r / 2 + 1);
      if (v[r + 1] < 1 || v[r + 1] > 6) fail(name, what + ": side not in 1..6");
      mp.boundary.push_back({patch_index(v[r], what), int(v[r + 1]) - 1});
    }
  }
  iga::check_multipatch(name, mp);
  return mp;
}

Multipatch read_gismo_xml_file(const std::string& path) { return read_gismo_xml(iga::read_text_file(path), path); }

}  // namespace hexsweep
