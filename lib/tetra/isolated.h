#pragma once
// Runs a tet mesher in a forked child process (tetrahedralize_isolated.cpp):
// TetGen fails assert()s or calls exit() on some inputs, and CGAL's Mesh_3 can
// fail preconditions; either would end the whole program. The child computes
// the TetMesh (its geometry and surface links; mesher and notes are the
// caller's) and streams it back through a pipe. An hexsweep::Error it throws
// is rethrown here; a std::exception becomes an InternalError; a child that
// dies becomes an InputError naming `mesher` and the last line it printed.
// Without fork (no process to spare) `work` runs here, unprotected.
// A child still running at `deadline` (mesh/deadline.h; none: no limit) is
// killed (SIGKILL) and a TimeLimitError says how long `mesher` ran.
#include <functional>
#include <string>

#include "mesh/deadline.h"
#include "mesh/meshes.h"

namespace hexsweep {

TetMesh run_isolated(const std::function<TetMesh()>& work, const std::string& mesher,
                     const Deadline& deadline = {});

}  // namespace hexsweep
