#pragma once
// The interactive 3D view of report.html: lib/report/viewer/viewer.js bundled
// with three.js at build time (lib/report/viewer/viewer.cmake) and embedded
// here, so pages stay self-contained and offline. Built with
// -DHEXSWEEP_3D_VIEW=OFF, the script is empty and the page says so.
#include <string>

namespace hexsweep {

// The minified script (an IIFE; runs after #view-data and #report-data exist). Empty when not built.
const std::string& report_viewer_script();
// three.js' LICENSE file (MIT), kept in every page that carries the script.
const std::string& report_viewer_licence();
// three.js version the script was bundled from ("" when not built).
const char* report_viewer_three_version();

}  // namespace hexsweep
