#pragma once
// G+Smo XML: TensorBSpline3 / TensorNurbs3 geometries and a MultiPatch with
// interfaces and boundary, laid out as G+Smo's own filedata/volumes/*.xml
// (docs/formats.md).
#include <string>

#include "spline/multipatch.h"

namespace hexsweep {

// Document text for `multipatch` (geometries id 0..n-1, MultiPatch id n).
std::string gismo_xml_string(const Multipatch& multipatch);
void write_gismo_xml_file(const std::string& path, const Multipatch& multipatch);

// Reads the first MultiPatch of the document (or, without one, every
// TensorBSpline3/TensorNurbs3 geometry in document order, without topology).
// Throws InputError on malformed XML or inconsistent data.
Multipatch read_gismo_xml(const std::string& text, const std::string& name);
Multipatch read_gismo_xml_file(const std::string& path);

}  // namespace hexsweep
