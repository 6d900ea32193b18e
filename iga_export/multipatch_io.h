#pragma once
// Reading and writing multipatch spline volumes in the IGA formats, chosen by
// file extension (docs/formats.md):
//   .xml          G+Smo XML (TensorBSpline3 / TensorNurbs3, MultiPatch)
//   .mfem         MFEM NURBS mesh v1.0
//   .txt          GeoPDEs multipatch geometry (# nurbs mesh v.2.1)
//   .vtu          VTK rational Bezier hexahedra (write only; binary zlib by
//                 default, `vtk_encoding` chooses, io/vtk_writer.h)
//   .h5           hexsweep HDF5 layout (docs/hdf5-layout.md)
// Writers are atomic and deterministic. Readers throw InputError naming the file.
#include <string>

#include "io/vtk_writer.h"
#include "spline/multipatch.h"

namespace hexsweep {

void write_multipatch(const std::string& path, const Multipatch& multipatch,
                     VtkEncoding vtk_encoding = VtkEncoding::zlib);
Multipatch read_multipatch(const std::string& path);

}  // namespace hexsweep
