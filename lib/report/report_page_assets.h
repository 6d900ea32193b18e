#pragma once
// The fixed CSS and script inlined into every report.html (kept apart from the
// page builder so the markup code stays readable).
namespace hexsweep {

// Stylesheet (light theme, print friendly, no external fonts).
const char* report_page_css();

// Script: checks every [data-key][data-value] element against the embedded
// report JSON (<script id="report-data">), marks <body data-check="ok:N"> or
// logs a console error, and makes tables with class "sortable" sortable.
const char* report_page_script();

}  // namespace hexsweep
