// MEDIT .mesh (ASCII) hex reader. Reference: the INRIA "libMeshb" keyword
// list; a file is a sequence of keywords, most followed by a count and that
// many fixed-width rows, indices 1-based, the last number of a row its
// reference id. MEDIT numbers a hex's nodes like VTK (bottom face, then the
// top face, node 4+k above node k), the way Gmsh and HexaLab read them.
#include <cmath>
#include <map>
#include <sstream>

#include "io/hex_readers.h"
#include "mesh/error.h"

namespace hexsweep::detail {

HexMesh read_hex_medit(const std::string& path, const std::string& text) {
  std::istringstream in(text);
  std::string tok;
  auto next = [&](const std::string& what) -> std::string {
    while (in >> tok) {
      if (tok[0] != '#') return tok;
      std::string rest;
      std::getline(in, rest);
    }
    throw InputError(path, "truncated MEDIT file (ended while reading " + what + ")");
  };
  auto number = [&](const std::string& what) -> double {
    const std::string t = next(what);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end) throw InputError(path, "MEDIT " + what + ": '" + t + "' is not a number");
    return v;
  };
  auto count = [&](const std::string& what) -> long {
    const double v = number(what + " count");
    if (v < 0 || v != std::floor(v) || v > 2e9) throw InputError(path, "MEDIT " + what + ": bad count");
    return long(v);
  };

  while (in >> tok && tok[0] == '#') std::getline(in, tok);  // leading comments
  if (!in || tok != "MeshVersionFormatted")
    throw InputError(path, "not a MEDIT ASCII file (does not start with 'MeshVersionFormatted')");
  number("version");
  // Row widths (numbers after the count, per row) of the sections we skip.
  const std::map<std::string, int> skip = {{"Edges", 3},           {"Triangles", 4},    {"Quadrilaterals", 5},
                                           {"Corners", 1},         {"RequiredVertices", 1}, {"Ridges", 1},
                                           {"RequiredEdges", 1},   {"RequiredTriangles", 1}, {"RequiredQuadrilaterals", 1},
                                           {"Normals", 3},         {"Tangents", 3},     {"NormalAtVertices", 2},
                                           {"TangentAtEdges", 3},  {"NormalAtTriangleVertices", 3}};
  const std::map<std::string, int> other_volumes = {{"Tetrahedra", 5}, {"Prisms", 7}, {"Pyramids", 6}};
  int dim = 3;
  HexMesh m;
  bool have_vertices = false, have_hexes = false;
  while (in >> tok) {
    if (tok[0] == '#') {
      std::getline(in, tok);
      continue;
    }
    if (tok == "End") break;
    if (tok == "Dimension") {
      dim = int(number("dimension"));
      if (dim != 3) throw InputError(path, "MEDIT dimension " + std::to_string(dim) + " (only 3 is supported)");
    } else if (tok == "Vertices") {
      const long n = count("Vertices");
      m.V.resize(n, 3);
      for (long i = 0; i < n; ++i) {
        for (int d = 0; d < 3; ++d) m.V(i, d) = number("vertex " + std::to_string(i));
        number("vertex reference");
      }
      have_vertices = true;
    } else if (tok == "Hexahedra") {
      const long n = count("Hexahedra");
      m.H.resize(n, 8);
      for (long h = 0; h < n; ++h) {
        for (int k = 0; k < 8; ++k) {
          const double id = number("hexahedron " + std::to_string(h));
          if (id != std::floor(id)) throw InputError(path, "MEDIT hexahedron " + std::to_string(h) + ": non-integer index");
          m.H(h, k) = int(id) - 1;
        }
        number("hexahedron reference");
      }
      have_hexes = true;
    } else if (auto it = skip.find(tok); it != skip.end()) {
      const long n = count(tok);
      for (long i = 0; i < n * it->second; ++i) number(tok);
    } else if (auto ov = other_volumes.find(tok); ov != other_volumes.end()) {
      const long n = count(tok);
      if (n > 0) throw InputError(path, "contains " + std::to_string(n) + " " + tok + " (only all-hex meshes can be read)");
    } else {
      throw InputError(path, "unknown MEDIT keyword '" + tok + "'");
    }
  }
  if (!have_vertices) throw InputError(path, "MEDIT file has no Vertices section");
  if (!have_hexes) throw InputError(path, "MEDIT file has no Hexahedra section");
  return m;
}

}  // namespace hexsweep::detail
