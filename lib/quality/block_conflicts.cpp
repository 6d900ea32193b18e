#include "quality/block_conflicts.h"

#include <algorithm>
#include <map>

namespace hexsweep {
namespace {

int cells(const BaseComplexBlock& b, int d) { return d == 0 ? b.a : (d == 1 ? b.b : b.c); }

std::array<int, 3> at(int d, int t, int x, int y) {
  std::array<int, 3> ijk{};
  ijk[size_t(d)] = t;
  ijk[size_t((d + 1) % 3)] = x;
  ijk[size_t((d + 2) % 3)] = y;
  return ijk;
}

int vertex(const BaseComplexBlock& b, const std::array<int, 3>& ijk) { return b.vertex(ijk[0], ijk[1], ijk[2]); }

// The vertex sequence of block edge (d, x, y), in canonical direction.
std::vector<int> edge_sequence(const BaseComplexBlock& b, int d, int x, int y) {
  std::vector<int> s;
  for (int t = 0; t <= cells(b, d); ++t) s.push_back(vertex(b, at(d, t, x, y)));
  if (s.back() < s.front()) std::reverse(s.begin(), s.end());
  return s;
}

// Sorted vertex ids on the rim of the face across direction d at t.
std::vector<int> face_rim(const BaseComplexBlock& b, int d, int t) {
  const int nx = cells(b, (d + 1) % 3), ny = cells(b, (d + 2) % 3);
  std::vector<int> rim;
  for (int x = 0; x <= nx; ++x)
    for (int y : {0, ny}) rim.push_back(vertex(b, at(d, t, x, y)));
  for (int y = 1; y < ny; ++y)
    for (int x : {0, nx}) rim.push_back(vertex(b, at(d, t, x, y)));
  std::sort(rim.begin(), rim.end());
  rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
  return rim;
}

// The direction to cut `b` so that its edges along `d` (or, d = -1, the block
// as a whole) get split: d itself when it has two cells, else the longest.
std::optional<BlockSplit> split_along(const BaseComplexBlock& b, int id, int d, const char* why) {
  if (d >= 0 && cells(b, d) >= 2) return BlockSplit{id, d, why};
  int best = -1;
  for (int e = 0; e < 3; ++e)
    if (e != d && cells(b, e) >= 2 && (best < 0 || cells(b, e) > cells(b, best))) best = e;
  if (best < 0) return std::nullopt;
  return BlockSplit{id, best, why};
}

}  // namespace

std::optional<BlockSplit> multipatch_conflict(const std::vector<BaseComplexBlock>& blocks) {
  const int nb = int(blocks.size());
  // Corners.
  for (int b = 0; b < nb; ++b) {
    const BaseComplexBlock& bl = blocks[size_t(b)];
    std::array<int, 8> c;
    for (int n = 0; n < 8; ++n) c[size_t(n)] = bl.vertex(n & 1 ? bl.a : 0, n & 2 ? bl.b : 0, n & 4 ? bl.c : 0);
    std::array<int, 8> s = c;
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) == s.end()) continue;
    // Prefer the direction along which two corners coincide.
    for (int d = 0; d < 3; ++d)
      for (int n = 0; n < 8; ++n)
        if (!(n >> d & 1) && c[size_t(n)] == c[size_t(n | 1 << d)])
          if (auto sp = split_along(bl, b, d, "two of its corners are one vertex")) return sp;
    if (auto sp = split_along(bl, b, -1, "two of its corners are one vertex")) return sp;
  }
  // Edges by their end vertices.
  struct EdgeUse {
    std::vector<int> sequence;
    int block, direction;
  };
  std::map<std::array<int, 2>, std::vector<EdgeUse>> edges;
  for (int b = 0; b < nb; ++b) {
    const BaseComplexBlock& bl = blocks[size_t(b)];
    for (int d = 0; d < 3; ++d)
      for (int x : {0, cells(bl, (d + 1) % 3)})
        for (int y : {0, cells(bl, (d + 2) % 3)}) {
          std::vector<int> s = edge_sequence(bl, d, x, y);
          auto& list = edges[{s.front(), s.back()}];
          for (const EdgeUse& u : list)
            if (u.sequence != s) {
              // Cut the one with more cells along the edge (a 1-cell edge cannot be cut).
              const bool here = cells(bl, d) >= cells(blocks[size_t(u.block)], u.direction);
              const int cb = here ? b : u.block, cd = here ? d : u.direction;
              if (auto sp = split_along(blocks[size_t(cb)], cb, cd, "two of its edges join the same two vertices"))
                return sp;
            }
          list.push_back({std::move(s), b, d});
        }
  }
  // Faces by their corners.
  std::map<std::array<int, 4>, std::vector<std::pair<std::vector<int>, std::array<int, 2>>>> faces;
  for (int b = 0; b < nb; ++b) {
    const BaseComplexBlock& bl = blocks[size_t(b)];
    for (int d = 0; d < 3; ++d)
      for (int t : {0, cells(bl, d)}) {
        const int nx = cells(bl, (d + 1) % 3), ny = cells(bl, (d + 2) % 3);
        std::array<int, 4> key{vertex(bl, at(d, t, 0, 0)), vertex(bl, at(d, t, nx, 0)), vertex(bl, at(d, t, 0, ny)),
                               vertex(bl, at(d, t, nx, ny))};
        std::sort(key.begin(), key.end());
        std::vector<int> rim = face_rim(bl, d, t);
        auto& list = faces[key];
        for (const auto& [other, where] : list)
          if (other != rim) {
            // Cut the face itself: along the longer of its two directions.
            const int e0 = (d + 1) % 3, e1 = (d + 2) % 3;
            const int e = cells(bl, e0) >= cells(bl, e1) ? e0 : e1;
            if (cells(bl, e) >= 2) return BlockSplit{b, e, "two of its faces have the same four corners"};
            const BaseComplexBlock& ob = blocks[size_t(where[0])];
            const int f0 = (where[1] + 1) % 3, f1 = (where[1] + 2) % 3;
            const int f = cells(ob, f0) >= cells(ob, f1) ? f0 : f1;
            if (cells(ob, f) >= 2) return BlockSplit{where[0], f, "two of its faces have the same four corners"};
          }
        list.push_back({std::move(rim), {b, d}});
      }
  }
  return std::nullopt;
}

}  // namespace hexsweep
