// libFuzzer harness for the strict spline-file readers. Built by
// scripts/fuzz.sh (clang only, not part of the default build) once per format:
// -DFUZZ_FORMAT=1 G+Smo XML, 2 MFEM NURBS, 3 GeoPDEs text, 4 HDF5 image.
// Contract under test: any input either parses into a multipatch that passes
// check_multipatch, or throws InputError; nothing else (no crash, no other
// exception, no sanitizer report).
#include <cstdint>
#include <cstdlib>
#include <string>

#include "iga_export/geopdes_txt.h"
#include "iga_export/gismo_xml.h"
#include "iga_export/hdf5_layout.h"
#include "iga_export/mfem_nurbs.h"
#include "iga_export/volume_check.h"
#include "mesh/error.h"

#ifndef FUZZ_FORMAT
#define FUZZ_FORMAT 1
#endif

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    hexsweep::Multipatch mp;
#if FUZZ_FORMAT == 1
    mp = hexsweep::read_gismo_xml(text, "fuzz.xml");
#elif FUZZ_FORMAT == 2
    mp = hexsweep::read_mfem_nurbs(text, "fuzz.mfem");
#elif FUZZ_FORMAT == 3
    mp = hexsweep::read_geopdes_txt(text, "fuzz.txt");
#else
    mp = hexsweep::read_hdf5_multipatch_image(text, "fuzz.h5");
#endif
    hexsweep::iga::check_multipatch("fuzz", mp);  // accepted data must be consistent
  } catch (const hexsweep::InputError&) {
  }
  return 0;  // any other exception escapes and is reported by libFuzzer
}
