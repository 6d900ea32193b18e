#pragma once
// The last step `hexsweep check --html` shares for hex meshes and spline files:
// the run-time figures into the report, the page written (report_html.h), and
// one line saying where, how big, and how long building the page took.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>

#include "report/report_html.h"
#include "report/run_report.h"

namespace hexsweep {

// `page_started`: when the page's pictures began; `run_started`: the command's
// start. rep.timings_s must be filled (the "report" entry included).
inline void write_check_page(const std::string& path, RunReport& rep, const ReportPictures& pictures,
                             std::chrono::steady_clock::time_point run_started,
                             std::chrono::steady_clock::time_point page_started) {
  using Clock = std::chrono::steady_clock;
  rep.total_s = std::chrono::duration<double>(Clock::now() - run_started).count();
  rep.peak_memory_mb = peak_memory_mb();
  write_report_html(path, rep, pictures);
  std::cout << "wrote " << path << " (" << std::filesystem::file_size(path) << " bytes, page built in "
            << std::chrono::duration<double>(Clock::now() - page_started).count() << " s)\n"
            << std::flush;
}

}  // namespace hexsweep
