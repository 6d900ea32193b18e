#!/usr/bin/env bash
# README command 1: install dependencies, build, and run the main job.
# With no argument it runs the whole pipeline on the built-in example (a
# twisted U-tube) into ./hexsweep-out/; arguments are passed to `hexsweep run`
# (e.g. `bash scripts/setup-and-run.sh model.off -c config.json -o out`).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/hexsweep run "$@"
