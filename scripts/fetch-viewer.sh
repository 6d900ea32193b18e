#!/usr/bin/env bash
# Installs the build-time inputs of report.html's 3D view (three.js and the
# esbuild bundler, versions pinned by lib/report/viewer/package-lock.json) from
# the npm registry into build-data/viewer/ (never committed). CMake runs this
# when the folder is missing; nothing from it is fetched when a page is viewed.
# Usage: scripts/fetch-viewer.sh [DEST]   (default: build-data/viewer)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
src="$root/lib/report/viewer"
dest="${1:-$root/build-data/viewer}"
if ! command -v npm >/dev/null 2>&1; then
  echo "fetch-viewer: npm not found; install it (Debian: apt-get install npm, or run scripts/install-deps.sh)" >&2
  exit 1
fi
mkdir -p "$dest"
# Up to date when the installed lock file equals the committed one.
if [ -f "$dest/node_modules/.package-lock.json" ] && cmp -s "$src/package-lock.json" "$dest/package-lock.json" &&
   [ -f "$dest/node_modules/three/package.json" ] && [ -e "$dest/node_modules/.bin/esbuild" ]; then
  exit 0
fi
cp "$src/package.json" "$src/package-lock.json" "$dest/"
# --ignore-scripts: esbuild's platform binary comes as its own npm package
# (@esbuild/linux-x64), so its download-on-install script is not needed.
if ! (cd "$dest" && npm ci --silent --no-audit --no-fund --ignore-scripts >/dev/null); then
  echo "fetch-viewer: 'npm ci' failed in $dest (is the npm registry reachable?)" >&2
  exit 1
fi
echo "fetch-viewer: three $(node -p "require('$dest/node_modules/three/package.json').version" 2>/dev/null || echo '?') in $dest"
