#include "iga_export/hdf5_layout.h"

#include <H5Cpp.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <functional>

#include "iga_export/volume_check.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

const char* const format_name = "hexsweep-multipatch";
const char* const knot_names[3] = {"knots_u", "knots_v", "knots_w"};

H5::DSetCreatPropList dataset_plist() {
  H5::DSetCreatPropList p;
  H5Pset_obj_track_times(p.getId(), false);  // same input, same bytes
  return p;
}

H5::Group make_group(H5::Group& parent, const std::string& name) {
  H5::LinkCreatPropList lcpl;
  hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(gcpl, false);
  const hid_t id = H5Gcreate2(parent.getId(), name.c_str(), lcpl.getId(), gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (id < 0) throw H5::GroupIException("make_group", "cannot create group " + name);
  H5::Group g(id);  // takes its own reference (HDF5 1.10 C++ API) ...
  H5Idec_ref(id);   // ... so drop ours, or the file stays open after close()
  return g;
}

template <typename T>
void write_array(H5::Group& g, const std::string& name, const T* data, std::vector<hsize_t> dims,
                 const H5::PredType& file_type, const H5::PredType& mem_type) {
  H5::DataSpace space(int(dims.size()), dims.data());
  H5::DataSet ds = g.createDataSet(name, file_type, space, dataset_plist());
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total > 0) ds.write(data, mem_type);
}

void write_doubles(H5::Group& g, const std::string& name, const std::vector<double>& v, std::vector<hsize_t> dims) {
  write_array(g, name, v.data(), dims, H5::PredType::IEEE_F64LE, H5::PredType::NATIVE_DOUBLE);
}

void write_ints(H5::Group& g, const std::string& name, const std::vector<int>& v, std::vector<hsize_t> dims) {
  write_array(g, name, v.data(), dims, H5::PredType::STD_I32LE, H5::PredType::NATIVE_INT);
}

void write_strings(H5::Group& g, const std::string& name, const std::vector<std::string>& v) {
  size_t len = 1;
  for (const auto& s : v) len = std::max(len, s.size());
  H5::StrType type(H5::PredType::C_S1, len);
  type.setStrpad(H5T_STR_NULLPAD);
  std::vector<char> buf(len * v.size(), '\0');
  for (size_t i = 0; i < v.size(); ++i) std::memcpy(buf.data() + i * len, v[i].data(), v[i].size());
  hsize_t dims[1] = {v.size()};
  H5::DataSpace space(1, dims);
  H5::DataSet ds = g.createDataSet(name, type, space, dataset_plist());
  if (!v.empty()) ds.write(buf.data(), type);
}

void write_int_attribute(H5::H5Object& obj, const std::string& name, int value) {
  H5::DataSet* unused = nullptr;
  (void)unused;
  H5::Attribute a = obj.createAttribute(name, H5::PredType::STD_I32LE, H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_INT, &value);
}

void write_string_attribute(H5::H5Object& obj, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, std::max<size_t>(1, value.size()));
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value);
}

void write_file(const std::string& file, const Multipatch& mp) {
  H5::FileCreatPropList fcpl;
  H5Pset_obj_track_times(fcpl.getId(), false);
  H5::FileAccPropList fapl;
  // Oldest compatible format: stable bytes across library versions of one build.
  H5Pset_libver_bounds(fapl.getId(), H5F_LIBVER_EARLIEST, H5F_LIBVER_LATEST);
  H5::H5File f(file, H5F_ACC_TRUNC, fcpl, fapl);
  H5::Group root = f.openGroup("/");
  write_string_attribute(root, "format", format_name);
  write_int_attribute(root, "format_version", hdf5_layout_version);
  write_int_attribute(root, "patch_count", int(mp.patches.size()));
  H5::Group patches = make_group(root, "patches");
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const SplineVolume& v = mp.patches[p];
    H5::Group g = make_group(patches, std::to_string(p));
    write_ints(g, "degrees", {v.basis[0].degree, v.basis[1].degree, v.basis[2].degree}, {3});
    for (int d = 0; d < 3; ++d) write_doubles(g, knot_names[d], v.basis[size_t(d)].knots, {v.basis[size_t(d)].knots.size()});
    std::vector<double> cp(size_t(v.control_points.rows()) * 3);
    for (Eigen::Index i = 0; i < v.control_points.rows(); ++i)
      for (int c = 0; c < 3; ++c) cp[size_t(3 * i + c)] = v.control_points(i, c);
    write_doubles(g, "control_points", cp, {hsize_t(v.control_points.rows()), 3});
    if (v.rational())
      write_doubles(g, "weights", std::vector<double>(v.weights.data(), v.weights.data() + v.weights.size()),
                    {hsize_t(v.weights.size())});
  }
  std::vector<int> in;
  for (const PatchInterface& f2 : mp.interfaces) {
    in.insert(in.end(), {f2.patch_a, f2.side_a, f2.patch_b, f2.side_b});
    for (int d = 0; d < 3; ++d) in.push_back(f2.direction_map[size_t(d)]);
    for (int d = 0; d < 3; ++d) in.push_back(f2.direction_same[size_t(d)] ? 1 : 0);
  }
  write_ints(root, "interfaces", in, {mp.interfaces.size(), 10});
  std::vector<int> bd;
  for (const PatchBoundary& b : mp.boundary) bd.insert(bd.end(), {b.patch, b.side});
  write_ints(root, "boundary", bd, {mp.boundary.size(), 2});
  if (!mp.quality.empty()) {
    H5::Group q = make_group(root, "quality");
    const size_t n = mp.quality.size();
    std::vector<std::string> status, remedy;
    std::vector<double> fields[5], neg;
    for (const PatchQuality& pq : mp.quality) {
      status.push_back(pq.status);
      remedy.push_back(pq.remedy);
      fields[0].push_back(pq.min_det_bound);
      fields[1].push_back(pq.scaled_jacobian_min);
      fields[2].push_back(pq.scaled_jacobian_mean);
      fields[3].push_back(pq.deviation_max_rel);
      fields[4].push_back(pq.deviation_rms_rel);
      neg.insert(neg.end(), {pq.negative_point[0], pq.negative_point[1], pq.negative_point[2]});
    }
    write_strings(q, "status", status);
    const char* names[5] = {"min_det_bound", "scaled_jacobian_min", "scaled_jacobian_mean", "deviation_max_rel",
                            "deviation_rms_rel"};
    for (int k = 0; k < 5; ++k) write_doubles(q, names[k], fields[k], {n});
    write_strings(q, "remedy", remedy);
    write_doubles(q, "negative_point", neg, {n, 3});
  }
  f.close();
}

// ---- reading ----

struct Reader {
  std::string name;
  hsize_t max_elements;  // our layout is uncompressed: no dataset holds more values than the file has bytes / 4
  [[noreturn]] void fail(const std::string& problem) const { throw InputError(name, problem); }

  std::vector<hsize_t> dims(const H5::DataSet& ds, const std::string& what) const {
    const H5::DataSpace s = ds.getSpace();
    const int rank = s.getSimpleExtentNdims();
    if (rank < 0 || rank > 2) fail(what + ": unexpected rank");
    std::vector<hsize_t> d(static_cast<size_t>(rank));
    if (rank > 0) s.getSimpleExtentDims(d.data());
    return d;
  }
  hsize_t checked_total(const std::vector<hsize_t>& d, const std::string& what) const {
    hsize_t t = 1;
    for (hsize_t x : d) {
      if (x > max_elements) fail(what + ": dataset larger than the file");
      t *= x;
      if (t > max_elements) fail(what + ": dataset larger than the file");
    }
    return t;
  }
  std::vector<double> doubles(const H5::Group& g, const std::string& path, std::vector<hsize_t>* shape) const {
    if (!g.nameExists(path)) fail("missing dataset " + path);
    H5::DataSet ds = g.openDataSet(path);
    if (ds.getTypeClass() != H5T_FLOAT) fail(path + ": not a floating-point dataset");
    const std::vector<hsize_t> d = dims(ds, path);
    std::vector<double> v(size_t(checked_total(d, path)));
    if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
    if (shape) *shape = d;
    return v;
  }
  std::vector<int> ints(const H5::Group& g, const std::string& path, std::vector<hsize_t>* shape) const {
    if (!g.nameExists(path)) fail("missing dataset " + path);
    H5::DataSet ds = g.openDataSet(path);
    if (ds.getTypeClass() != H5T_INTEGER) fail(path + ": not an integer dataset");
    const std::vector<hsize_t> d = dims(ds, path);
    std::vector<int> v(size_t(checked_total(d, path)));
    if (!v.empty()) ds.read(v.data(), H5::PredType::NATIVE_INT);
    if (shape) *shape = d;
    return v;
  }
  std::vector<std::string> strings(const H5::Group& g, const std::string& path, size_t n) const {
    if (!g.nameExists(path)) fail("missing dataset " + path);
    H5::DataSet ds = g.openDataSet(path);
    if (ds.getTypeClass() != H5T_STRING) fail(path + ": not a string dataset");
    const std::vector<hsize_t> d = dims(ds, path);
    if (d.size() != 1 || d[0] != n) fail(path + ": expected " + std::to_string(n) + " strings");
    H5::StrType ft = ds.getStrType();
    if (ft.isVariableStr()) fail(path + ": variable-length strings are not part of the layout");
    const size_t len = ft.getSize();
    if (len == 0 || len > 4096) fail(path + ": bad string length");
    H5::StrType mt(H5::PredType::C_S1, len);
    mt.setStrpad(H5T_STR_NULLPAD);
    std::vector<char> buf(len * n + 1, '\0');
    if (n > 0) ds.read(buf.data(), mt);
    std::vector<std::string> out;
    for (size_t i = 0; i < n; ++i) {
      std::string s(buf.data() + i * len, len);
      s.resize(std::strlen(s.c_str()));
      out.push_back(s);
    }
    return out;
  }
};

Multipatch read_file(H5::H5File& f, const std::string& name, std::uintmax_t bytes) {
  Reader r{name, std::min<hsize_t>(hsize_t(bytes / 4 + 16), hsize_t(iga::max_control_points) * 3)};
  H5::Group root = f.openGroup("/");
  if (!root.attrExists("format")) r.fail("not a hexsweep multipatch HDF5 file (no 'format' attribute)");
  {
    H5::Attribute a = root.openAttribute("format");
    if (a.getTypeClass() != H5T_STRING) r.fail("'format' attribute is not a string");
    H5::StrType t = a.getStrType();
    if (t.isVariableStr() || t.getSize() > 256) r.fail("'format' attribute has an unexpected type");
    std::string s;
    a.read(t, s);
    if (s.c_str() != std::string(format_name)) r.fail("format '" + s.substr(0, 40) + "' is not " + format_name);
  }
  if (!root.attrExists("format_version")) r.fail("missing format_version attribute");
  {
    H5::Attribute a = root.openAttribute("format_version");
    if (a.getTypeClass() != H5T_INTEGER || a.getSpace().getSimpleExtentNpoints() != 1) r.fail("bad format_version attribute");
    int v = 0;
    a.read(H5::PredType::NATIVE_INT, &v);
    if (v != hdf5_layout_version) r.fail("format_version " + std::to_string(v) + " is not supported (expected " +
                                         std::to_string(hdf5_layout_version) + ")");
  }
  if (!root.nameExists("patches")) r.fail("missing group /patches");
  H5::Group patches = root.openGroup("patches");
  const hsize_t n = patches.getNumObjs();
  if (n == 0) r.fail("no patches");
  if (n > 10000000) r.fail("too many patches");
  Multipatch mp;
  for (hsize_t p = 0; p < n; ++p) {
    const std::string key = std::to_string(p);
    const std::string where = "/patches/" + key;
    if (!patches.nameExists(key)) r.fail("missing group " + where + " (patches must be numbered 0..n-1)");
    H5::Group g = patches.openGroup(key);
    SplineVolume v;
    std::vector<hsize_t> shape;
    const std::vector<int> deg = r.ints(g, "degrees", &shape);
    if (deg.size() != 3 || shape.size() != 1) r.fail(where + "/degrees: expected 3 integers");
    for (int d = 0; d < 3; ++d) {
      v.basis[size_t(d)].degree = deg[size_t(d)];
      v.basis[size_t(d)].knots = r.doubles(g, knot_names[d], &shape);
      if (shape.size() != 1) r.fail(where + "/" + knot_names[d] + ": expected a 1-D dataset");
      const std::string problem = iga::knot_vector_problem(v.basis[size_t(d)]);
      if (!problem.empty()) r.fail(where + " " + knot_names[d] + ": " + problem);
    }
    const std::vector<double> cp = r.doubles(g, "control_points", &shape);
    if (shape.size() != 2 || shape[1] != 3) r.fail(where + "/control_points: expected an n x 3 dataset");
    v.control_points = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        cp.data(), Eigen::Index(shape[0]), 3);
    if (g.nameExists("weights")) {
      const std::vector<double> w = r.doubles(g, "weights", &shape);
      if (shape.size() != 1) r.fail(where + "/weights: expected a 1-D dataset");
      v.weights = Eigen::Map<const Eigen::VectorXd>(w.data(), Eigen::Index(w.size()));
    }
    const std::string problem = iga::volume_problem(v);
    if (!problem.empty()) r.fail(where + ": " + problem);
    mp.patches.push_back(std::move(v));
  }
  std::vector<hsize_t> shape;
  const std::vector<int> in = r.ints(root, "interfaces", &shape);
  if (shape.size() != 2 || shape[1] != 10) r.fail("/interfaces: expected an n x 10 integer dataset");
  for (size_t i = 0; i < shape[0]; ++i) {
    const int* x = in.data() + 10 * i;
    PatchInterface f2;
    f2.patch_a = x[0], f2.side_a = x[1], f2.patch_b = x[2], f2.side_b = x[3];
    for (int d = 0; d < 3; ++d) {
      f2.direction_map[size_t(d)] = x[4 + d];
      if (x[7 + d] != 0 && x[7 + d] != 1) r.fail("/interfaces: orientation entry not 0 or 1");
      f2.direction_same[size_t(d)] = x[7 + d] == 1;
    }
    mp.interfaces.push_back(f2);
  }
  const std::vector<int> bd = r.ints(root, "boundary", &shape);
  if (shape.size() != 2 || shape[1] != 2) r.fail("/boundary: expected an n x 2 integer dataset");
  for (size_t i = 0; i < shape[0]; ++i) mp.boundary.push_back({bd[2 * i], bd[2 * i + 1]});
  if (root.nameExists("quality")) {
    H5::Group q = root.openGroup("quality");
    const size_t np = mp.patches.size();
    mp.quality.resize(np);
    const std::vector<std::string> status = r.strings(q, "status", np), remedy = r.strings(q, "remedy", np);
    const char* names[5] = {"min_det_bound", "scaled_jacobian_min", "scaled_jacobian_mean", "deviation_max_rel",
                            "deviation_rms_rel"};
    double PatchQuality::*members[5] = {&PatchQuality::min_det_bound, &PatchQuality::scaled_jacobian_min,
                                        &PatchQuality::scaled_jacobian_mean, &PatchQuality::deviation_max_rel,
                                        &PatchQuality::deviation_rms_rel};
    for (int k = 0; k < 5; ++k) {
      const std::vector<double> v = r.doubles(q, names[k], &shape);
      if (shape.size() != 1 || v.size() != np) r.fail(std::string("/quality/") + names[k] + ": expected one value per patch");
      for (size_t p = 0; p < np; ++p) mp.quality[p].*members[k] = v[p];
    }
    const std::vector<double> neg = r.doubles(q, "negative_point", &shape);
    if (shape.size() != 2 || shape[0] != np || shape[1] != 3) r.fail("/quality/negative_point: expected n x 3");
    for (size_t p = 0; p < np; ++p) {
      mp.quality[p].status = status[p];
      mp.quality[p].remedy = remedy[p];
      mp.quality[p].negative_point = Vec3(neg[3 * p], neg[3 * p + 1], neg[3 * p + 2]);
    }
  }
  iga::check_multipatch(name, mp);
  return mp;
}

template <typename F>
Multipatch guarded_read(const std::string& name, F&& open_and_read) {
  H5::Exception::dontPrint();
  try {
    return open_and_read();
  } catch (const H5::Exception& e) {
    throw InputError(name, "HDF5 error: " + std::string(e.getCDetailMsg()) + " (" + e.getFuncName() + ")");
  }
}

}  // namespace

void write_hdf5_multipatch(const std::string& path, const Multipatch& mp) {
  iga::check_multipatch_for_output(path, mp);
  H5::Exception::dontPrint();
  AtomicPath tmp(path);
  try {
    write_file(tmp.temporary(), mp);
  } catch (const H5::Exception& e) {
    throw OutputError(path, "HDF5 error: " + std::string(e.getCDetailMsg()));
  }
  tmp.commit();
}

Multipatch read_hdf5_multipatch(const std::string& path) {
  return guarded_read(path, [&] {
    if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path, "not an HDF5 file (or cannot be opened)");
    H5::H5File f(path, H5F_ACC_RDONLY);
    std::error_code ec;
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    return read_file(f, path, ec ? 0 : bytes);
  });
}

Multipatch read_hdf5_multipatch_image(const std::string& bytes, const std::string& name) {
  return guarded_read(name, [&] {
    if (bytes.size() < 8) throw InputError(name, "not an HDF5 file");
    H5::FileAccPropList fapl;
    H5Pset_fapl_core(fapl.getId(), 1 << 16, false);
    H5Pset_file_image(fapl.getId(), const_cast<char*>(bytes.data()), bytes.size());
    H5::H5File f(name, H5F_ACC_RDONLY, H5::FileCreatPropList::DEFAULT, fapl);
    return read_file(f, name, bytes.size());
  });
}

}  // namespace hexsweep
