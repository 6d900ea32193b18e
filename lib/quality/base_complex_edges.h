#pragma once
// The edges of the base complex (block edges), e.g. for base_complex.vtp.
#include <vector>

#include "quality/base_complex.h"

namespace hexsweep {

// The 12 edges of every block's cuboid as polylines of mesh vertex ids, each
// edge shared by several blocks listed once (compared as vertex sequences, in
// either direction). Order: by block, then the block's edges along i, j, k.
std::vector<std::vector<int>> base_complex_edges(const BaseComplex& bc);

}  // namespace hexsweep
