#!/usr/bin/env bash
# Installs every Debian package hexsweep needs to build, test and verify.
# Idempotent: does nothing (no apt-get update) when all packages are present.
set -euo pipefail

BUILD_PKGS="build-essential cmake ccache pkg-config libeigen3-dev libcgal-dev libtet1.5-dev \
libopenmesh-dev libhdf5-dev hdf5-tools libgtest-dev libtbb-dev libcli11-dev nlohmann-json3-dev \
libsuitesparse-dev libgmp-dev libmpfr-dev libboost-dev libpugixml-dev"
# Independent consumers used by the test-suite to check what we write.
TEST_PKGS="python3-vtk9 octave octave-nurbs libcgal-demo chromium"
# Batch workflow (workflow/, docs/batch.md) and the one-node Slurm cluster its test brings up.
TEST_PKGS="$TEST_PKGS snakemake slurmctld slurmd slurm-client munge"

want="$BUILD_PKGS"
if [ "${1:-}" = "--with-test-tools" ]; then want="$want $TEST_PKGS"; fi
# npm fetches three.js and esbuild for report.html's 3D view at configure time
# (scripts/fetch-viewer.sh); any npm already on PATH will do.
if ! command -v npm >/dev/null 2>&1; then want="$want npm"; fi

missing=""
for p in $want; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -z "$missing" ]; then
  echo "install-deps: all packages present"
  exit 0
fi
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
echo "install-deps: installing$missing"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends $missing
