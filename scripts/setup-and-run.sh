#!/usr/bin/env bash
# README command 1: install dependencies, build, and run the main job.
# With no argument it runs on the built-in example (a twisted U-tube).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
if [ $# -eq 0 ]; then
  ./build/hexsweep tetmesh -o hexsweep-out/tet.vtu
else
  ./build/hexsweep tetmesh "$@"
fi
