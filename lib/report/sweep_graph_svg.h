#pragma once
// The sweep graph of a branching sweep for report.html (docs/bifurcations.md):
// every branch a bar along u, from its first to its last level; every split
// or merge a vertical connector at its u joining the branches it ends and
// starts; every closure across a cut (docs/config.md, "Several cuts") a dashed
// loop from the end of the branch that meets the cut back to the start of the
// one that leaves it. Lanes follow a depth-first walk through the events, so
// a branch's parts sit next to it.
//
//   std::string sweep_graph_svg(b)
//     An <svg class="sweep-graph"> with one <rect class="branch"
//     data-branch="k"> per branch, one <g class="event" data-event="k"> per
//     event and one <path class="closure" data-cut="cuts[i]"> per closure.
//     Branches without u (reports older than the field) are drawn by level
//     instead (the axis then says "level").
//   std::string sweep_section_html(r)
//     The report's "Sweep" section: the summary line, the graph and tables of
//     branches, events and closures; empty when the sweep did not branch.
#include <string>

#include "report/run_report.h"

namespace hexsweep {

std::string sweep_graph_svg(const HexReport::Branching& b);

std::string sweep_section_html(const RunReport& r);

}  // namespace hexsweep
