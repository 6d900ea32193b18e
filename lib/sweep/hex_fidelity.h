#pragma once
// How faithfully a hex mesh fills the volume of its input surface (issue 5,
// "Fidelity to the input"): volume difference and distances both ways.
#include "geometry/surface_projector.h"
#include "mesh/meshes.h"

namespace hexsweep {

struct HexFidelity {
  double input_volume = 0;
  double hex_volume = 0;       // enclosed by the boundary quads (each split into 4 triangles at its centroid)
  double volume_error = 0;     // |hex - input| / input
  double diagonal = 0;         // input bounding-box diagonal
  double input_to_hex = 0;     // max over input vertices and triangle centroids of the distance to the hex boundary, / diagonal
  double hex_to_input = 0;     // max over hex boundary vertices of the distance to the input, / diagonal
  int boundary_quads = 0;
};

// Hex boundary as triangles (4 per quad around the quad's centroid), outward.
SurfaceMesh hex_boundary_surface(const HexMesh& mesh);

// Preconditions: `input_projector` is built on `input`; conforming hex mesh.
HexFidelity measure_fidelity(const HexMesh& mesh, const SurfaceMesh& input, const SurfaceProjector& input_projector);

}  // namespace hexsweep
