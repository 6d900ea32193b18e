#!/usr/bin/env bash
# Fetches the real models the integration tests and examples use into
# ./build-data (never committed): CGAL's data set from Debian's libcgal-demo
# and the closed Stanford bunny from the npm package `bunny`.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build-data
tarball=/usr/share/doc/libcgal-dev/data.tar.gz
if [ -f "$tarball" ] && [ ! -d build-data/cgal/meshes ]; then
  mkdir -p build-data/cgal
  tar -xzf "$tarball" -C build-data/cgal --strip-components=1 data/meshes
fi
if command -v npm >/dev/null 2>&1 && [ ! -d build-data/npm/node_modules/bunny ]; then
  mkdir -p build-data/npm
  (cd build-data/npm && npm install --silent --no-audit --no-fund bunny@1 >/dev/null 2>&1) ||
    echo "fetch-data: npm bunny not available (tests that need it are skipped)"
fi
echo "fetch-data: $(ls build-data/cgal/meshes 2>/dev/null | wc -l) CGAL meshes in build-data/cgal/meshes"
