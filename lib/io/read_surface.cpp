// read_surface: format sniffing and structural pre-checks here, parsing by
// OpenMesh into a raw face soup (our own importer, so OpenMesh's halfedge
// structure never drops non-manifold faces that validation must report).
#include "io/read_surface.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mesh/error.h"

namespace hexsweep {
namespace {

namespace fs = std::filesystem;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;

// Collects vertices and polygons exactly as the reader delivers them.
class SoupImporter : public OpenMesh::IO::BaseImporter {
 public:
  std::vector<Vec3d> points;
  std::vector<std::vector<int>> faces;

  OpenMesh::VertexHandle add_vertex(const Vec3f& p) override { return add_vertex(Vec3d(p[0], p[1], p[2])); }
  OpenMesh::VertexHandle add_vertex(const Vec3d& p) override {
    points.push_back(p);
    return OpenMesh::VertexHandle(int(points.size()) - 1);
  }
  OpenMesh::VertexHandle add_vertex() override { return add_vertex(Vec3d(0, 0, 0)); }
  OpenMesh::FaceHandle add_face(const VHandles& ids) override {
    std::vector<int> f;
    f.reserve(ids.size());
    for (const auto& h : ids) f.push_back(h.idx());
    faces.push_back(std::move(f));
    return OpenMesh::FaceHandle(int(faces.size()) - 1);
  }
  void set_point(OpenMesh::VertexHandle v, const Vec3f& p) override {
    if (v.idx() >= 0 && size_t(v.idx()) < points.size()) points[size_t(v.idx())] = Vec3d(p[0], p[1], p[2]);
  }
  size_t n_vertices() const override { return points.size(); }
  size_t n_faces() const override { return faces.size(); }
  size_t n_edges() const override { return 0; }

  // Everything else (normals, colours, texture coordinates, halfedges) is ignored.
  OpenMesh::HalfedgeHandle add_edge(OpenMesh::VertexHandle, OpenMesh::VertexHandle) override { return OpenMesh::HalfedgeHandle(); }
  OpenMesh::FaceHandle add_face(OpenMesh::HalfedgeHandle) override { return OpenMesh::FaceHandle(); }
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(OpenMesh::FaceHandle, int) override {}
  void set_halfedge(OpenMesh::VertexHandle, OpenMesh::HalfedgeHandle) override {}
  void set_normal(OpenMesh::VertexHandle, const Vec3f&) override {}
  void set_normal(OpenMesh::VertexHandle, const Vec3d&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::VertexHandle, const Vec3f&) override {}
  void set_color(OpenMesh::VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(OpenMesh::VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(OpenMesh::VertexHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_next(OpenMesh::HalfedgeHandle, OpenMesh::HalfedgeHandle) override {}
  void set_face(OpenMesh::HalfedgeHandle, OpenMesh::FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(OpenMesh::VertexHandle, const Vec3f&) override {}
  void set_texcoord(OpenMesh::HalfedgeHandle, const Vec3f&) override {}
  void set_status(OpenMesh::HalfedgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::EdgeHandle, const Vec3f&) override {}
  void set_color(OpenMesh::EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(OpenMesh::EdgeHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void set_normal(OpenMesh::FaceHandle, const Vec3f&) override {}
  void set_normal(OpenMesh::FaceHandle, const Vec3d&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(OpenMesh::FaceHandle, const Vec3f&) override {}
  void set_color(OpenMesh::FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(OpenMesh::FaceHandle, const OpenMesh::Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
};

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot read file (") + std::strerror(errno) + ")");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "read error");
  return ss.str();
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Tokenizer over an ASCII file that skips '#' comments (OFF, OBJ).
struct Tokens {
  std::istringstream in;
  explicit Tokens(const std::string& text) : in(text) {}
  bool next(std::string& tok) {
    while (in >> tok) {
      if (tok[0] != '#') return true;
      std::string rest;
      std::getline(in, rest);
    }
    return false;
  }
};

bool parse_double(const std::string& tok, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(tok.c_str(), &end);
  return end != tok.c_str() && *end == '\0';
}

bool parse_int(const std::string& tok, long& v) {
  char* end = nullptr;
  v = std::strtol(tok.c_str(), &end, 10);
  return end != tok.c_str() && *end == '\0';
}

struct Expected {
  long vertices = -1, faces = -1;  // -1: format has no header counts
  // Full-precision coordinates from our ASCII pass (OpenMesh's OFF and OBJ
  // readers round to float); empty when the format is binary.
  std::vector<double> coords;
  // ASCII OFF only: the file rewritten as plain "OFF" without comments, normals,
  // texture coordinates or colours (OpenMesh's OFF reader trips over comments
  // between records and over undeclared face colours, both common in the wild).
  std::string normalized;
};

// OFF: "[ST][C][N][4][n]OFF" then "nv nf ne", nv vertex rows, nf face rows.
// Walks the whole ASCII file so truncation and bad numbers get exact messages.
Expected check_off(const std::string& path, const std::string& text) {
  Tokens t(text);
  std::string magic;
  if (!t.next(magic) || magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0)
    throw InputError(path, "not an OFF file (first word is not 'OFF')");
  const bool with_normals = magic.find('N') != std::string::npos && magic.find('N') < magic.size() - 3;
  const bool with_colors = magic.find('C') != std::string::npos && magic.find('C') < magic.size() - 3;
  const bool with_tex = magic.rfind("ST", 0) == 0;
  if (magic.find('4') != std::string::npos || magic.find('n') != std::string::npos)
    throw InputError(path, "OFF variant '" + magic + "' (non-3D vertices) is not supported");
  std::string tok;
  long nv = 0, nf = 0, ne = 0;
  {
    // "OFF BINARY" files are left to OpenMesh; their counts are checked after reading.
    std::string a;
    if (!t.next(a)) throw InputError(path, "truncated OFF header (no vertex/face counts)");
    if (a == "BINARY") return {};
    std::string b, c;
    if (!parse_int(a, nv) || !t.next(b) || !parse_int(b, nf) || !t.next(c) || !parse_int(c, ne) || nv < 0 || nf < 0)
      throw InputError(path, "malformed OFF header (expected 'vertices faces edges' counts)");
  }
  const int per_vertex = 3 + (with_normals ? 3 : 0) + (with_tex ? 2 : 0);
  std::string line;
  // Vertex rows: OFF colours are optional and of variable width, so read per line.
  std::istringstream& in = t.in;
  std::getline(in, line);  // rest of the header line
  Expected e{nv, nf, {}, {}};
  e.coords.reserve(size_t(3 * nv));
  std::ostringstream norm;
  norm << "OFF\n" << nv << ' ' << nf << " 0\n";
  for (long i = 0; i < nv;) {
    if (!std::getline(in, line))
      throw InputError(path, "truncated: the header announces " + std::to_string(nv) + " vertices, the file ends after " +
                                 std::to_string(i));
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    std::vector<std::string> toks;
    while (ls >> tok) toks.push_back(tok);
    if (toks.empty()) continue;
    if (int(toks.size()) < per_vertex)
      throw InputError(path, "vertex " + std::to_string(i) + " has " + std::to_string(toks.size()) +
                                 " numbers, expected at least " + std::to_string(per_vertex) + " (truncated?)");
    for (int k = 0; k < 3; ++k) {
      double v;
      if (!parse_double(toks[size_t(k)], v))
        throw InputError(path, "vertex " + std::to_string(i) + ": '" + toks[size_t(k)] + "' is not a number");
      if (!std::isfinite(v)) throw InputError(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
      e.coords.push_back(v);
    }
    norm << toks[0] << ' ' << toks[1] << ' ' << toks[2] << '\n';
    (void)with_colors;
    ++i;
  }
  for (long f = 0; f < nf; ++f) {
    long k = 0;
    if (!t.next(tok))
      throw InputError(path, "truncated: the header announces " + std::to_string(nf) + " faces, the file ends after " +
                                 std::to_string(f));
    if (!parse_int(tok, k) || k < 0) throw InputError(path, "face " + std::to_string(f) + ": bad corner count '" + tok + "'");
    if (k < 3) throw InputError(path, "face " + std::to_string(f) + " has " + std::to_string(k) + " corners (fewer than 3)");
    norm << k;
    for (long j = 0; j < k; ++j) {
      long id;
      if (!t.next(tok))
        throw InputError(path, "truncated: the file ends inside face " + std::to_string(f) + " of " + std::to_string(nf));
      if (!parse_int(tok, id)) throw InputError(path, "face " + std::to_string(f) + ": '" + tok + "' is not an index");
      if (id < 0 || id >= nv)
        throw InputError(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + ", but there are " +
                                   std::to_string(nv) + " vertices");
      norm << ' ' << id;
    }
    norm << '\n';
    std::getline(in, line);  // optional face colour
  }
  e.normalized = norm.str();
  return e;
}

// OBJ: counts 'v' and 'f' records and checks indices (OpenMesh would index out of range).
Expected check_obj(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string line, key, tok;
  long nv = 0, nf = 0, lineno = 0;
  bool any_record = false;
  std::vector<double> coords;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    if (!(ls >> key) || key[0] == '#') continue;
    if (key == "v") {
      any_record = true;
      for (int k = 0; k < 3; ++k) {
        double v;
        if (!(ls >> tok) || !parse_double(tok, v))
          throw InputError(path, "line " + std::to_string(lineno) + ": vertex needs three numbers (truncated?)");
        if (!std::isfinite(v)) throw InputError(path, "vertex " + std::to_string(nv) + " has a non-finite coordinate");
        coords.push_back(v);
      }
      ++nv;
    } else if (key == "f") {
      any_record = true;
      int corners = 0;
      while (ls >> tok) {
        long id;
        if (!parse_int(tok.substr(0, tok.find('/')), id) || id == 0)
          throw InputError(path, "line " + std::to_string(lineno) + ": bad face index '" + tok + "'");
        const long abs_id = id > 0 ? id - 1 : nv + id;
        if (abs_id < 0 || abs_id >= nv)
          throw InputError(path, "line " + std::to_string(lineno) + ": face refers to vertex " + std::to_string(id) +
                                     " (only " + std::to_string(nv) + " vertices so far)");
        ++corners;
      }
      if (corners < 3)
        throw InputError(path, "line " + std::to_string(lineno) + ": face has " + std::to_string(corners) + " corners (fewer than 3)");
      ++nf;
    } else if (key == "vn" || key == "vt" || key == "vp" || key == "g" || key == "o" || key == "s" ||
               key == "usemtl" || key == "mtllib" || key == "l" || key == "p") {
      any_record = true;
    } else {
      throw InputError(path, "line " + std::to_string(lineno) + ": unknown OBJ record '" + key + "' (not an OBJ file?)");
    }
  }
  if (!any_record) throw InputError(path, "no OBJ records (empty mesh)");
  return {nv, nf, std::move(coords), {}};
}

std::uint32_t le32(const std::string& s, size_t at) {
  std::uint32_t v = 0;
  for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(s[at + size_t(k)]);
  return v;
}

// STL: binary when the size is exactly 84 + 50 n (n from the header), ASCII when
// it starts with "solid" and is complete text; anything else is an error.
Expected check_stl(const std::string& path, const std::string& text) {
  const bool solid = text.rfind("solid", 0) == 0;
  if (text.size() >= 84) {
    const std::uint64_t n = le32(text, 80);
    if (text.size() == 84 + 50 * n) return {-1, long(n), {}, {}};
  }
  if (!solid) {
    if (text.size() < 84) throw InputError(path, "not an STL file (too short for binary STL, no 'solid' header)");
    const std::uint64_t n = le32(text, 80);
    throw InputError(path, "binary STL of " + std::to_string(text.size()) + " bytes, but its header announces " +
                               std::to_string(n) + " triangles (" + std::to_string(84 + 50 * n) + " bytes): truncated or corrupt");
  }
  std::istringstream in(text);
  std::string tok;
  long facets = 0, endfacets = 0, vertices = 0;
  bool endsolid = false;
  while (in >> tok) {
    if (tok == "facet") ++facets;
    else if (tok == "endfacet") ++endfacets;
    else if (tok == "endsolid") endsolid = true;
    else if (tok == "vertex") {
      for (int k = 0; k < 3; ++k) {
        double v;
        if (!(in >> tok) || !parse_double(tok, v))
          throw InputError(path, "ASCII STL vertex " + std::to_string(vertices) + " needs three numbers (truncated?)");
        if (!std::isfinite(v)) throw InputError(path, "ASCII STL vertex " + std::to_string(vertices) + " has a non-finite coordinate");
      }
      ++vertices;
    }
  }
  if (!endsolid || facets != endfacets || vertices != 3 * facets)
    throw InputError(path, "truncated ASCII STL (" + std::to_string(facets) + " facets begun, " + std::to_string(endfacets) +
                               " ended, " + (endsolid ? "" : "no 'endsolid'") + ")");
  return {-1, facets, {}, {}};
}

// PLY: magic, format and the vertex/face element counts from the header.
Expected check_ply(const std::string& path, const std::string& text) {
  if (text.rfind("ply", 0) != 0 || (text.size() > 3 && text[3] != '\n' && text[3] != '\r'))
    throw InputError(path, "not a PLY file (first line is not 'ply')");
  const auto end = text.find("end_header");
  if (end == std::string::npos) throw InputError(path, "truncated PLY header (no 'end_header')");
  std::istringstream in(text.substr(0, end));
  std::string line, a, b;
  long nv = -1, nf = -1;
  bool format = false, ascii = false;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    ls >> a;
    if (a == "format") {
      ls >> b;
      format = b == "ascii" || b == "binary_little_endian" || b == "binary_big_endian";
      ascii = b == "ascii";
    } else if (a == "element") {
      long n;
      ls >> b >> n;
      if (!ls) throw InputError(path, "malformed PLY element line '" + line + "'");
      if (b == "vertex") nv = n;
      if (b == "face") nf = n;
    }
  }
  if (!format) throw InputError(path, "PLY header has no valid 'format' line");
  if (nv < 0 || nf < 0) throw InputError(path, "PLY header declares no vertex or no face element");
  if (ascii) {
    // Each vertex and face is one line; a short file is truncated.
    std::istringstream body(text.substr(text.find('\n', end) + 1));
    long lines = 0;
    while (std::getline(body, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos) ++lines;
    if (lines < nv + nf)
      throw InputError(path, "truncated: the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                                 " faces, the file has " + std::to_string(lines) + " data lines");
  }
  return {nv, nf, {}, {}};
}

}  // namespace

SurfaceMesh read_surface(const std::string& path, std::vector<std::string>* notes) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "file not found");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a mesh file");
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext != ".off" && ext != ".obj" && ext != ".stl" && ext != ".ply")
    throw InputError(path, "unknown extension '" + ext + "' (expected .off, .obj, .stl or .ply)");
  const std::string text = read_all(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, "empty file");

  Expected expect;
  if (ext == ".off") expect = check_off(path, text);
  else if (ext == ".obj") expect = check_obj(path, text);
  else if (ext == ".stl") expect = check_stl(path, text);
  else expect = check_ply(path, text);

  SoupImporter soup;
  OpenMesh::IO::Options opt;  // geometry only
  bool ok = false;
  {
    // OpenMesh reports problems on its own streams; our message is the one that counts.
    omerr().disable();
    omlog().disable();
    omout().disable();
    try {
      if (!expect.normalized.empty()) {
        std::istringstream in(expect.normalized);
        ok = OpenMesh::IO::IOManager().read(in, "off", soup, opt);
      } else {
        ok = OpenMesh::IO::IOManager().read(path, soup, opt);
      }
    } catch (const std::exception& e) {
      omerr().enable();
      omlog().enable();
      omout().enable();
      throw InputError(path, std::string("OpenMesh could not read the file (") + e.what() + ")");
    }
    omerr().enable();
    omlog().enable();
    omout().enable();
  }
  if (!ok) throw InputError(path, "OpenMesh could not parse the file (malformed or truncated)");
  if (expect.vertices >= 0 && long(soup.points.size()) != expect.vertices)
    throw InputError(path, "read " + std::to_string(soup.points.size()) + " vertices, but the header announces " +
                               std::to_string(expect.vertices) + " (truncated or corrupt)");
  if (expect.faces >= 0 && long(soup.faces.size()) != expect.faces)
    throw InputError(path, "read " + std::to_string(soup.faces.size()) + " faces, but the file announces " +
                               std::to_string(expect.faces) + " (truncated or corrupt)");
  if (soup.points.empty()) throw InputError(path, "empty mesh (no vertices)");
  if (soup.faces.empty()) throw InputError(path, "empty mesh (no faces)");

  const bool exact = expect.coords.size() == 3 * soup.points.size();
  SurfaceMesh m;
  m.V.resize(Eigen::Index(soup.points.size()), 3);
  for (size_t i = 0; i < soup.points.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      double x = soup.points[i][d];
      if (exact) {
        // Same vertex, full precision; a mismatch beyond float rounding means
        // our pass and OpenMesh's disagree about the file.
        const double full = expect.coords[3 * i + size_t(d)];
        if (std::isfinite(x) && std::abs(full - x) > 1e-6 * std::max(1.0, std::abs(full)))
          throw InputError(path, "vertex " + std::to_string(i) + " reads differently in two passes (malformed file)");
        x = full;
      }
      if (!std::isfinite(x)) throw InputError(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
      m.V(Eigen::Index(i), d) = x;
    }
  }
  size_t tris = 0, polygons = 0, max_corners = 3;
  for (const auto& f : soup.faces) {
    if (f.size() < 3) throw InputError(path, "a face has fewer than three corners");
    for (int id : f)
      if (id < 0 || id >= int(soup.points.size())) throw InputError(path, "a face refers to a vertex that does not exist");
    tris += f.size() - 2;
    if (f.size() > 3) ++polygons;
    max_corners = std::max(max_corners, f.size());
  }
  m.F.resize(Eigen::Index(tris), 3);
  Eigen::Index r = 0;
  for (const auto& f : soup.faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) m.F.row(r++) << f[0], f[k], f[k + 1];
  if (polygons > 0 && notes)
    notes->push_back(path + ": triangulated " + std::to_string(polygons) + " polygon" + (polygons > 1 ? "s" : "") +
                     " (up to " + std::to_string(max_corners) + " corners) into triangles");
  return m;
}

}  // namespace hexsweep
