#!/usr/bin/env bash
# README command 2: install dependencies and test tools, fetch test models,
# build, and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --with-test-tools
bash scripts/fetch-data.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"
