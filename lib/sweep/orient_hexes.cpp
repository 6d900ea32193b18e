#include "sweep/orient_hexes.h"

#include <algorithm>
#include <array>
#include <vector>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// Outward faces of a positively oriented hex (VTK node order).
constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

double volume6(const HexMesh& m, Eigen::Index h) {
  static constexpr int tets[6][4] = {{0, 1, 2, 6}, {0, 2, 3, 6}, {0, 3, 7, 6}, {0, 7, 4, 6}, {0, 4, 5, 6}, {0, 5, 1, 6}};
  double v = 0;
  for (const auto& t : tets)
    v += tet_volume(m.V.row(m.H(h, t[0])), m.V.row(m.H(h, t[1])), m.V.row(m.H(h, t[2])), m.V.row(m.H(h, t[3])));
  return v;
}

struct FaceRef {
  std::array<int, 4> key;  // sorted node ids
  int hex, face;
};

// +1 if face f of hex a and face g of hex b run in opposite cyclic orders.
int relative(const HexMesh& m, int a, int f, int b, int g) {
  std::array<int, 4> p, q;
  for (int c = 0; c < 4; ++c) p[size_t(c)] = m.H(a, kFaces[f][c]), q[size_t(c)] = m.H(b, kFaces[g][c]);
  const int start = int(std::find(q.begin(), q.end(), p[0]) - q.begin());
  return q[size_t((start + 1) % 4)] == p[1] ? -1 : 1;  // same direction: inconsistent
}

}  // namespace

int orient_hexes(HexMesh& mesh) {
  const int nh = int(mesh.H.rows());
  std::vector<FaceRef> faces;
  faces.reserve(size_t(nh) * 6);
  for (int h = 0; h < nh; ++h)
    for (int f = 0; f < 6; ++f) {
      FaceRef r{{}, h, f};
      for (int c = 0; c < 4; ++c) r.key[size_t(c)] = mesh.H(h, kFaces[f][c]);
      std::sort(r.key.begin(), r.key.end());
      faces.push_back(r);
    }
  std::sort(faces.begin(), faces.end(), [](const FaceRef& a, const FaceRef& b) { return a.key < b.key; });
  std::vector<std::vector<std::array<int, 3>>> adj(static_cast<size_t>(nh));  // (other hex, my face, its face)
  for (size_t i = 0; i < faces.size();) {
    size_t j = i;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2) throw InternalError("orient_hexes: a face is shared by more than two hexes");
    if (j - i == 2) {
      adj[size_t(faces[i].hex)].push_back({faces[i + 1].hex, faces[i].face, faces[i + 1].face});
      adj[size_t(faces[i + 1].hex)].push_back({faces[i].hex, faces[i + 1].face, faces[i].face});
    }
    i = j;
  }
  std::vector<int> sign(size_t(nh), 0);  // +1 keep, -1 flip
  std::vector<int> component(size_t(nh), -1);
  std::vector<double> volume;
  int flipped = 0;
  for (int seed = 0; seed < nh; ++seed) {
    if (sign[size_t(seed)]) continue;
    const int comp = int(volume.size());
    volume.push_back(0);
    sign[size_t(seed)] = 1;
    std::vector<int> stack{seed};
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      component[size_t(a)] = comp;
      for (const auto& [b, f, g] : adj[size_t(a)]) {
        const int want = sign[size_t(a)] * relative(mesh, a, f, b, g);
        if (sign[size_t(b)] == 0) {
          sign[size_t(b)] = want;
          stack.push_back(b);
        } else if (sign[size_t(b)] != want) {
          throw InternalError("orient_hexes: the hex mesh is not orientable as assembled");
        }
      }
    }
  }
  for (int h = 0; h < nh; ++h) volume[size_t(component[size_t(h)])] += sign[size_t(h)] * volume6(mesh, h);
  for (int h = 0; h < nh; ++h) {
    if (volume[size_t(component[size_t(h)])] < 0) sign[size_t(h)] = -sign[size_t(h)];
    if (sign[size_t(h)] < 0) {
      const Eigen::Matrix<int, 1, 4> low = mesh.H.row(h).leftCols(4);
      mesh.H.row(h).leftCols(4) = mesh.H.row(h).rightCols(4);
      mesh.H.row(h).rightCols(4) = low;
      ++flipped;
    }
  }
  return flipped;
}

}  // namespace hexsweep
