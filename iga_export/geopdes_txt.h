#pragma once
// GeoPDEs multipatch geometry text files ("# nurbs mesh v.2.1", as written by
// the Octave NURBS toolbox's nrbexport and read by GeoPDEs' mp_geo_read_nurbs
// and G+Smo's readGeompFile). docs/formats.md lists what we write.
#include <array>
#include <ostream>
#include <string>

#include "spline/multipatch.h"

namespace hexsweep {

// Writes `multipatch` (checked first) in the v.2.1 layout: header, patches
// (homogeneous coordinates, weights), INTERFACE blocks (flag ornt1 ornt2),
// one SUBDOMAIN with all patches, one BOUNDARY per boundary face.
void write_geopdes_txt(std::ostream& out, const Multipatch& multipatch);
void write_geopdes_txt_file(const std::string& path, const Multipatch& multipatch);

// Parses v.2.1 (and v.0.7) files of volumes (ndim 3, rdim 1..3). `name` labels
// error messages. Throws InputError on any malformed or inconsistent content.
Multipatch read_geopdes_txt(const std::string& text, const std::string& name);
Multipatch read_geopdes_txt_file(const std::string& path);

// GeoPDEs / nrbmultipatch face orientation of an interface: flag -1 when face
// 1's first parameter runs along face 2's second one (face parameters: the two
// remaining directions in increasing order), ornt_k -1 when face 1's k-th
// parameter runs against its partner on face 2.
std::array<int, 3> geopdes_orientation(const PatchInterface& f);
// The inverse: an interface from GeoPDEs numbers (patches and sides 0-based).
PatchInterface interface_from_geopdes(int patch1, int side1, int patch2, int side2, int flag, int ornt1, int ornt2);

}  // namespace hexsweep
