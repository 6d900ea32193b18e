#pragma once
// The automatic constraint search of the hex-mesh pipeline (hexmesh_pipeline.h,
// HexmeshPipelineConfig::automatic_*): which sweeps it tries, how their hex
// meshes are ranked, and the lines that say so in the run's warnings.
//
//   automatic_candidates(surface, config, found) -> candidates in the order tried:
//     with config.automatic_faces, first the end faces: at each end of the
//     input surface's geodesic diameter, the two crease-bounded faces around
//     the end vertex (field/crease_faces.h, creases: config.hex.feature_angle)
//     of at most config.automatic_face_area x the surface area that lie
//     farthest from the other end on average, paired (up to four candidates,
//     disjoint pairs, face selectors; a smooth end has no such face); then,
//     when config.automatic_extremities finds more than two extremities of
//     `surface` (field/extremities.h; `found` receives them when not null),
//     the extremity designs: for each of the first
//     config.automatic_extremity_mins extremities, the min on its region and
//     the max on every other one (geodesic selectors); then
//     geodesic-diameter end regions of each radius in config.automatic_radii,
//     then (config.automatic_axes) slabs config.automatic_slab x the extent
//     thick at both ends of each principal axis of `surface` (area-weighted,
//     largest spread first). Each candidate's `sweep` is config.sweep with only
//     the constraints changed, so running the pipeline with that sweep (and
//     automatic_radii = {radius} for an end-region candidate) reproduces it.
//   candidate_rank(hex, limits) -> a tuple ordered like "better" (docs/config.md):
//     first, a mesh that misses at most limits.gross_miss of the shape (the
//     larger of volume error and input->hex distance) beats one that misses
//     more, whatever their inverted hexes: a mesh without two thirds of the
//     femur is no mesh of it, one inverted hex is a local defect; then
//     fewest inverted hexes; then fewest folded inside (valid at the corners,
//     trilinear det J not proven positive: quality/trilinear_jacobian.h, a
//     degenerate corner or a warped face), which no certified patch can
//     interpolate (after inverted ones, since the screening's inverted hexes
//     may still go in the untangler and folded ones rarely do); then fidelity: a mesh that fills the shape
//     (fills_shape with limits.fidelity), else the one missing least of it (the larger
//     of volume error and input->hex distance); then fewest blocks of the base
//     complex; then the highest minimum scaled Jacobian.
//   candidate_figures(hex) -> "3 inverted, min SJ -0.12, mean SJ 0.93, volume
//     error 0.4%, input->hex 0.2%, 7 blocks" (", 1 folded inside" after the
//     inverted count when there are any).
//   describe_extremities(e) -> one line: how many, where, persistence, region.
//   why_better(winner, runner_up, limits) -> the first criterion of candidate_rank
//     on which they differ, in words with both figures.
#include <string>
#include <tuple>
#include <vector>

#include "field/extremities.h"
#include "field/sweep_config.h"
#include "mesh/meshes.h"
#include "sweep/hexmesh_from_layouts.h"

namespace hexsweep {

struct HexmeshPipelineConfig;

struct AutomaticCandidate {
  SweepConfig sweep;
  std::string label;  // e.g. "end regions 5%", "slabs across principal axis 1 (1, 0, 0)"
  enum class Kind { end_regions, slabs, extremities, end_faces };
  Kind kind = Kind::end_regions;
};

std::vector<AutomaticCandidate> automatic_candidates(const SurfaceMesh& surface, const HexmeshPipelineConfig& config,
                                                     Extremities* found = nullptr);

std::string describe_extremities(const Extremities& e);

// What candidate_rank compares fidelity with (HexmeshPipelineConfig::fidelity_limit
// and automatic_gross_miss).
struct RankLimits {
  double fidelity = 0.05;
  double gross_miss = 0.2;
};
using CandidateRank = std::tuple<bool, int, int, bool, double, int, double>;
CandidateRank candidate_rank(const HexStageResult& hex, const RankLimits& limits);

std::string candidate_figures(const HexStageResult& hex);

std::string why_better(const HexStageResult& winner, const HexStageResult& runner_up,
                       const RankLimits& limits);

}  // namespace hexsweep
