#!/usr/bin/env bash
# Fuzzes the spline-file readers with libFuzzer (clang, ASan + UBSan).
# Not part of the default build or CI. Usage:
#   scripts/fuzz.sh [SECONDS_PER_FORMAT=60] [FORMATS="xml mfem txt h5"]
# Seeds: tests/data/iga/seeds (+ tests/data/iga/*.{xml,mfem,txt,h5}); the growing
# corpus and any crash reproducers go to build-fuzz/ (never committed).
set -euo pipefail
seconds=${1:-60}
formats=${2:-"xml mfem txt h5"}
root=$(cd "$(dirname "$0")/.." && pwd)
out=$root/build-fuzz
mkdir -p "$out"
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not installed (apt-get install -y clang)"; exit 1; }
hdf5_inc=$(pkg-config --cflags hdf5 2>/dev/null || echo -I/usr/include/hdf5/serial)
hdf5_lib=$(pkg-config --libs-only-L hdf5 2>/dev/null || echo -L/usr/lib/x86_64-linux-gnu/hdf5/serial)
srcs="$root/iga_export/text_scan.cpp $root/iga_export/volume_check.cpp $root/lib/spline/spline_eval.cpp
      $root/lib/spline/knot_vector.cpp $root/iga_export/patch_topology.cpp $root/iga_export/gismo_xml.cpp
      $root/iga_export/geopdes_txt.cpp $root/iga_export/mfem_nurbs.cpp $root/iga_export/hdf5_layout.cpp
      $root/lib/mesh/atomic_file.cpp"
declare -A id=([xml]=1 [mfem]=2 [txt]=3 [h5]=4)
for f in $formats; do
  bin=$out/fuzz_$f
  stale=0
  [[ -x $bin ]] || stale=1
  for s in $root/fuzz/fuzz_readers.cpp $srcs $root/iga_export/*.h; do [[ $s -nt $bin ]] && stale=1; done
  if (( stale )); then
    clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -DFUZZ_FORMAT=${id[$f]} -I"$root/lib" -I"$root" -isystem /usr/include/eigen3 $hdf5_inc \
      "$root/fuzz/fuzz_readers.cpp" $srcs $hdf5_lib -lhdf5_cpp -lhdf5 -lpugixml -o "$bin"
  fi
  corpus=$out/corpus_$f
  mkdir -p "$corpus"
  cp -n "$root"/tests/data/iga/seeds/*."$f" "$root"/tests/data/iga/*."$f" "$corpus"/ 2>/dev/null || true
  echo "== fuzzing $f for ${seconds}s"
  # libhdf5 itself mallocs sizes read from damaged metadata; let malloc fail
  # (HDF5 then reports an error, which we turn into InputError) instead of aborting.
  # libhdf5 1.10 also leaks a few bytes on some failed opens: no leak checks for h5.
  asan=allocator_may_return_null=1
  [[ $f == h5 ]] && asan=$asan:detect_leaks=0
  (cd "$out" && ASAN_OPTIONS=$asan "$bin" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 "$corpus" 2>&1 | tail -4)
done
