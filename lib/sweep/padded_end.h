#pragma once
// Padded sweep ends (paper §6: "a process similar to the padding [41] may be
// carried out to offset these extraordinary points to the interior").
//
// A plain cap (sweep_caps.h) makes the last hex layer lie on the end surface:
// the rim hexes then have one face on the wall and one on the cap, meeting at
// the rim edge, which only one hex touches. Where the end region continues the
// wall smoothly (a dome, a rounded end region) those two faces are nearly
// coplanar and the rim hexes are flat or inverted whatever the optimiser does.
//
// A padded end gives the rim edge a second hex. The last n_ring layers of the
// inner quad Q become an end block: disk t (t = 0..n_ring) of the block is an
// (n_u + 1) x (n_v + 1) grid on layer e + t (e = first layer of the block)
// that fills the inside of ring loop t of that layer, so disk 0 is Q of layer e
// and disk n_ring covers the whole end layout on the surface. The ring patches
// end on the slanted face through ring loop t of layer e + t (t = 0..n_ring):
// their outer rows run a little further along the sweep than their inner rows,
// stretched over the last few layers (join_layouts). Every rim edge is then
// shared by a ring hex (wall face) and an end-block hex (cap face), each
// turning about 90 degrees instead of one hex turning 180.
//
// Cost: one more block per padded end (7 for a sweep padded at both ends);
// the four singular curves of Q's corners now end at interior nodes where the
// end block meets the ring, and four short singular curves (the corner spokes
// of the slanted face) reach the surface at the end block's corners.
#include <vector>

#include "skeleton2d/slice_layout.h"

namespace hexsweep {

// The angle (degrees) at the rim of a sweep end between the end surface and
// the wall, seen at the scale of `scale` (model units): per rim vertex, the
// direction from the rim into the end layout (along its ring line, to the
// first ring at least `scale` away) against the direction along the wall (the
// same rim vertex on the layers inwards, to the first at least `scale` away);
// about 90 at a crease, near 180 where the end surface continues the wall
// smoothly. Measured at two cells rather than one so that a fillet smaller than
// the hexes reads as the crease it is at the mesh's resolution.
//   layers: the joined layouts in sweep order; end 0: layers.front(), 1: back().
// Returns the median over the rim vertices (180 when a rim vertex does not move
// between layers: the end continues the wall in place).
// Precondition: one numbering, at least two layers.
double end_rim_angle(const std::vector<SliceLayout>& layers, int end, double scale);

// The point of `layout` at reference coordinates (x, y) of its topology: Q
// vertex (i, j) sits at (i, j), ring-r vertex k on the boundary of the square
// [-r, n_u + r] x [-r, n_v + r], evenly spaced along each side as perimeter
// vertex k is along Q's side; points in between are bilinear in the quads (in
// (ring, along) coordinates for ring quads). Points beyond ring n_ring are
// clamped to it.
Vec3 layout_point(const SliceLayout& layout, const LayoutTopology& topo, double x, double y);

// Disk t (0 <= t <= n_ring) of a padded end block on `layer`: one point per Q
// vertex (rows numbered by topo.inner_id), the Q grid scaled onto the square of
// ring t, mapped by layout_point. Its perimeter vertex k is exactly ring-t
// vertex k of `layer`.
Eigen::MatrixX3d end_block_disk(const SliceLayout& layer, const LayoutTopology& topo, int t);

}  // namespace hexsweep
