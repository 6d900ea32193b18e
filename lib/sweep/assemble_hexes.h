#pragma once
// Hex assembly of a bifurcation-free sweep (paper §6): choose n_W + 1 layouts
// by arc length, carry the ends onto the surface (sweep_caps.h), and join quad k
// of layer l with quad k of layer l + 1 into hex (nodes 0-3 on layer l, 4-7 on
// layer l + 1), which the SliceLayout contract makes positively oriented. Ends
// where the surface runs on smoothly past the rim are padded (padded_end.h).
#include <array>
#include <string>
#include <vector>

#include "geometry/surface_projector.h"
#include "sweep/sweep_graph.h"

namespace hexsweep {

// How a sweep end is closed: `cap` puts the last hex layer on the end surface
// (5 blocks); `padded` adds an end block so no rim edge has a single hex
// (padded_end.h); `automatic` pads an end whose rim angle exceeds padding_angle.
enum class SweepEnd { automatic, cap, padded };

// How a branching sweep joins the layouts at a split or merge
// (bifurcation_junction.h): `basic` puts one saddle patch between two parts
// (a valence-6 boundary node on each side), `valence5` two with a bridge
// block between them (two valence-5 nodes each side; paper §5, Fig. 8).
enum class BifurcationStyle { basic, valence5 };

struct AssembleConfig {
  int n_w = 0;              // hex layers along the sweep; 0: from arc length (below)
  double layer_scale = 1.0; // with n_w = 0: layer thickness / mean in-slice edge length
  bool cap_min = true;      // carry the first layout onto the surface before it
  bool cap_max = true;      // carry the last layout onto the surface beyond it
  int layout_smoothing = 30;  // in-slice Laplacian sweeps per layer (smooth_layout.h); 0: off
  SweepEnd ends = SweepEnd::automatic;  // both ends
  // Per branch (a chain is branch 0), per (min, max) end: an automatic end
  // carried onto the surface takes the other style than its rim angle picks.
  // run_hexmesh_pipeline's retry of the ends that keep hexes no patch can take
  // sets it, so only those ends switch and every other end keeps its choice.
  // Branches beyond the vector's size switch nothing.
  std::vector<std::array<bool, 2>> switch_ends;
  // Branching sweeps only; run_hexmesh_pipeline sets it from SweepConfig::bifurcation.
  BifurcationStyle bifurcation = BifurcationStyle::basic;
  double padding_angle = 150.0;  // degrees, as seen one cell from the rim; automatic: pad where
                                 // end_rim_angle (two cells) exceeds 180 - 2 (180 - padding_angle)
  double borderline_degrees = 15.0;  // SweepEndZone::borderline
};

// A free end of the sweep (a min or max it starts or stops at; not an end that
// joins a bifurcation or closes across a cut) and the hex layers near it.
struct SweepEndZone {
  int side = 0;                         // 0: a min end, 1: a max end
  int branch = 0;                       // the branch it ends (a chain: 0)
  int first_layer = 0, last_layer = 0;  // hex layers near the end, inclusive (sweep_end_zone_span)
  bool padded = false;
  double rim_angle = 0;  // end_rim_angle, degrees
  // The automatic choice was close: the rim angle within borderline_degrees
  // of the threshold.
  bool borderline = false;

  bool holds(int layer) const { return layer >= first_layer && layer <= last_layer; }
};

// The layers near a sweep end of a branch of n_w layers: an eighth of it, at
// least 2, the band an end's style can spoil. side 0: from layer 0, 1: up to n_w - 1.
std::array<int, 2> sweep_end_zone_span(int n_w, int side);

struct SweepHexes {
  HexMesh mesh;
  // Layout patch per hex: 0 = inner quad Q, 1..4 ring, 5 / 6 = end block of a
  // padded min / max end.
  Eigen::VectorXi hex_patch;
  Eigen::VectorXi hex_layer;      // layer 0..n_w-1 along the sweep per hex (end blocks: the
                                  // layer their disk t sits on, counted along the sweep)
  // (patch, i, j, layer) per vertex: layout labels and layer; end-block vertices
  // (interior of disks 1..n_ring) have patch 5 / 6 and their grid (i, j).
  Eigen::MatrixX4i vertex_label;
  std::vector<SliceLayout> layers;  // the n_w + 1 layouts that were joined
  int n_w = 0;                    // layers along the sweep through Q
  int body_layers = 0;            // layers of the ring patches: n_w minus n_ring per padded end
  std::array<bool, 2> padded = {false, false};  // (min, max) end padded
  std::array<double, 2> rim_angle = {0, 0};     // end_rim_angle of the (min, max) end, degrees
  std::array<std::string, 2> end_reason;        // why each end is capped or padded
  // Every free end, in branch order (min before max); layers as in hex_layer.
  std::vector<SweepEndZone> end_zones;
  // The base complex's corners on the end rims (boundary corners p_c of the
  // first and last body layer): the optimiser keeps them.
  std::vector<int> corner_vertices;
  double sweep_length = 0;        // arc length of the capped chain
  double cap_travel[2] = {0, 0};  // mean distance the end layouts were carried (min, max)
  int cap_ray_misses = 0;
  bool flipped = false;           // true if the layouts were clockwise (node order was fixed)
  // Closed sweeps around a cut (closed_sweep.h): the quads of layer 0, where
  // the last layer was merged into the first (a block boundary), and the
  // quarter turns by which the first layout was renumbered to meet the last.
  bool closed = false;
  Eigen::MatrixX4i seam_faces;
  int seam_rotation = 0;
};

// Joins consecutive layouts of one numbering into hexes. If the stack is
// negatively oriented overall (layouts clockwise with respect to the sweep,
// against the contract) node rows 0-3 and 4-7 are swapped and `flipped` is set.
// `padded` (min, max): the first / last n_ring layers form an end block
// (padded_end.h). Preconditions: at least two layouts, one resolution; with
// padding, at least n_ring + 1 layers beyond the padded end blocks (ConfigError).
SweepHexes join_layouts(const std::vector<SliceLayout>& layers, std::array<bool, 2> padded = {false, false});

// The whole assembly from the layout graph. `projector` (the input surface) is
// needed for caps; pass nullptr to join the chain as it is. Throws TopologyError
// for a branching graph (bifurcations come later).
SweepHexes assemble_hexes(const SweepGraph& graph, const SurfaceProjector* projector,
                          const AssembleConfig& config = {});

// The same for one chain of layouts already in sweep order (one resolution).
// open_end (min, max): that end continues into a bifurcation junction, so it
// is neither carried onto the surface nor padded, and its corners are not
// locked (end_reason says "joins a bifurcation").
SweepHexes assemble_chain(std::vector<SliceLayout> chain, const SurfaceProjector* projector,
                          const AssembleConfig& config = {}, std::array<bool, 2> open_end = {false, false});

}  // namespace hexsweep
