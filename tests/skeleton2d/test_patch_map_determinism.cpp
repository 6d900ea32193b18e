// map_patch_grid must not depend on where the heap puts CGAL's face blocks.
//
// CGAL's finite_edges iterator reports each edge from whichever of its two
// faces has the lower address, so code that walks it sees an order that
// changes with the heap layout (issue 19: one run in ten of the built-in
// U-tube, and every run with ASLR off, gave other last bits). This executable
// replaces the global operator new so that, while `descending` is set, every
// allocation comes from a bump arena handed out from the top down: each new
// face block then lies below the previous one, the opposite of the usual
// order, which turns every cross-block address comparison around. The result
// must be bit-identical to the one with ordinary allocation.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>
#include <string>

#include "skeleton2d/patch_map.h"

namespace {

constexpr std::size_t arena_bytes = std::size_t(64) << 20;
bool descending = false;
bool arena_overflowed = false;
char* arena_lo = nullptr;
char* arena_top = nullptr;

void* allocate(std::size_t n) {
  if (descending && arena_lo) {
    const std::size_t k = (n + 15) & ~std::size_t(15);  // malloc's alignment
    if (std::size_t(arena_top - arena_lo) >= k) {
      arena_top -= k;
      return arena_top;
    }
    arena_overflowed = true;
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}

void release(void* p) {
  if (!p) return;
  if (arena_lo && static_cast<char*>(p) >= arena_lo && static_cast<char*>(p) < arena_lo + arena_bytes) return;
  std::free(p);
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

namespace {

using namespace hexsweep;

struct PatchInput {
  int W = 0, H = 0;
  double spacing = 0;
  std::array<Eigen::MatrixX2d, 4> sides;
};

PatchInput read_patch(const std::string& path) {
  std::ifstream f(path);
  std::stringstream body;
  for (std::string line; std::getline(f, line);)
    if (!line.empty() && line[0] != '#') body << line << '\n';
  PatchInput in;
  body >> in.W >> in.H >> in.spacing;
  for (auto& s : in.sides) {
    int n = 0;
    body >> n;
    s.resize(n, 2);
    for (int r = 0; r < n; ++r) body >> s(r, 0) >> s(r, 1);
  }
  if (!body) in.W = 0;
  return in;
}

bool bit_identical(const Eigen::MatrixX2d& a, const Eigen::MatrixX2d& b) {
  return a.rows() == b.rows() && std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

TEST(PatchMap, SameBitsWhateverTheHeapAddresses) {
  const PatchInput in =
      read_patch(std::string(HEXSWEEP_TEST_DATA_DIR) + "/skeleton2d/patch_map_start_slice.txt");
  ASSERT_EQ(in.W, 34) << "test data missing or unreadable";
  PatchMapStats st;
  const Eigen::MatrixX2d usual = map_patch_grid(in.sides, in.W, in.H, in.spacing, &st);
  ASSERT_EQ(usual.rows(), (in.W - 1) * (in.H - 1));
  EXPECT_EQ(st.flipped_image_triangles, 0);
  EXPECT_EQ(st.unlocated_points, 0);

  arena_lo = static_cast<char*>(std::malloc(arena_bytes));
  ASSERT_NE(arena_lo, nullptr);
  arena_top = arena_lo + arena_bytes;
  descending = true;
  const Eigen::MatrixX2d reversed = map_patch_grid(in.sides, in.W, in.H, in.spacing);
  descending = false;
  EXPECT_FALSE(arena_overflowed) << "the arena was too small: part of the run had ordinary allocation";
  EXPECT_LT(arena_top, arena_lo + arena_bytes) << "nothing came from the arena";
  EXPECT_TRUE(bit_identical(usual, reversed)) << "the patch map depends on heap addresses";

  // And again with ordinary allocation after the arena (another heap state).
  EXPECT_TRUE(bit_identical(usual, map_patch_grid(in.sides, in.W, in.H, in.spacing)));
  std::free(arena_lo);  // nothing allocated from it is alive
  arena_lo = arena_top = nullptr;
}

}  // namespace
