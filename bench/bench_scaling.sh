#!/usr/bin/env bash
# Scaling benchmark: `hexsweep run` on the built-in twisted U-tube at about
# 20k, 100k, 370k and 1M hexes (--resolution), on 1 and 2 threads, and a
# Markdown table of wall time, CPU time and peak memory per stage, every
# number read from the run's report.json (`stage_resources`, docs/report-schema.md)
# plus the output file sizes. Used for the table in docs/results.md and README.
#
#   bench/bench_scaling.sh [--sizes LIST] [--threads LIST] [--keep] [--out FILE]
#   bench/bench_scaling.sh --model SURFACE [--config JSON] --element-sizes LIST ...
#
#   --sizes LIST    comma-separated subset of 20k,100k,370k,1M (default: all)
#   --model SURFACE a real model instead of the built-in tube, meshed at each
#                   --element-sizes length (model units, largest first; the
#                   size column then shows the length), with --config JSON
#   --threads LIST  comma-separated thread counts (default: 1,2)
#   --keep          keep the output folders (their path is printed on stderr)
#   --out FILE      also write the table to FILE
#   HEXSWEEP=path   the executable (default: ./build/hexsweep of the repository)
#
# Runs are sequential (wall times); with 1 thread OpenBLAS/OpenMP are held to
# one thread too. Exit status: 0 when every run finished (exit 0 or 5: files
# written), 1 otherwise. Needs /usr/bin/python3 (standard library only).
set -uo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
hexsweep="${HEXSWEEP:-$repo/build/hexsweep}"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
sizes="20k,100k,370k,1M"
threads="1,2"
keep=0
out=""
model=""
config=""
element_sizes=""
while [ $# -gt 0 ]; do
  case "$1" in
    --sizes) sizes="$2"; shift ;;
    --threads) threads="$2"; shift ;;
    --keep) keep=1 ;;
    --out) out="$2"; shift ;;
    --model) model="$2"; shift ;;
    --config) config="$2"; shift ;;
    --element-sizes) element_sizes="$2"; shift ;;
    -h | --help) sed -n '2,23p' "$0"; exit 0 ;;
    *) echo "bench_scaling.sh: unknown option $1" >&2; exit 1 ;;
  esac
  shift
done
if [ ! -x "$hexsweep" ]; then
  echo "bench_scaling.sh: no hexsweep executable at $hexsweep (build it, or set HEXSWEEP)" >&2
  exit 1
fi
resolution() {
  case "$1" in
    20k) echo "" ;;           # the default: 20.7k hexes
    100k) echo "16,16,0" ;;
    370k) echo "24,24,0" ;;
    1M) echo "34,34,450" ;;
    *) echo "bench_scaling.sh: unknown size $1 (20k, 100k, 370k, 1M)" >&2; return 1 ;;
  esac
}
if [ -n "$model" ]; then
  if [ ! -f "$model" ] || [ -z "$element_sizes" ]; then
    echo "bench_scaling.sh: --model needs an existing surface file and --element-sizes" >&2
    exit 1
  fi
  sizes="$element_sizes"
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/hexsweep-scaling.XXXXXX")"
if [ "$keep" = 1 ]; then echo "bench_scaling.sh: outputs in $work" >&2; else trap 'rm -rf "$work"' EXIT; fi

status=0
runs=()
for s in ${sizes//,/ }; do
  if [ -n "$model" ]; then res=""; else res="$(resolution "$s")" || exit 1; fi
  for t in ${threads//,/ }; do
    dir="$work/$s-t$t"
    args=(--quiet --threads "$t" run -o "$dir")
    [ -n "$res" ] && args+=(--resolution "$res")
    if [ -n "$model" ]; then
      args+=("$model" --element-size "$s")
      [ -n "$config" ] && args+=(-c "$config")
    fi
    echo "bench_scaling.sh: $s hexes, $t thread(s): hexsweep ${args[*]}" >&2
    if [ "$t" = 1 ]; then
      OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 "$hexsweep" "${args[@]}" > "$work/$s-t$t.log" 2>&1
    else
      "$hexsweep" "${args[@]}" > "$work/$s-t$t.log" 2>&1
    fi
    rc=$?
    if [ "$rc" != 0 ] && [ "$rc" != 5 ]; then
      echo "bench_scaling.sh: $s, $t threads: exit $rc: $(tail -1 "$work/$s-t$t.log")" >&2
      status=1
      continue
    fi
    runs+=("$s|$t|$dir")
  done
done

what="built-in twisted U-tube (\`hexsweep run --resolution ...\`)"
[ -n "$model" ] && what="$(basename "$model")${config:+ with $(basename "$config")} (\`hexsweep run --element-size ...\`; size = element size)"
table="$("$py" - "$(nproc)" "$(uptime | sed 's/.*load average: //')" "$what" "${runs[@]}" <<'PY'
import json, os, sys
cores, load, what, runs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
rows = []
stage_names = []
for r in runs:
    size, threads, d = r.split('|')
    rep = json.load(open(os.path.join(d, 'report.json')))
    st = rep.get('stage_resources') or []
    for s in st:
        if s['stage'] not in stage_names:
            stage_names.append(s['stage'])
    files = {f: os.path.getsize(os.path.join(d, f)) for f in rep.get('output_files', []) if os.path.exists(os.path.join(d, f))}
    rows.append((size, int(threads), rep, {s['stage']: s for s in st}, files))
def f(x, nd=1):
    return '—' if x is None else ('%.*f' % (nd, x))
print('Machine: %s cores, load average %s at the end; %s.' % (cores, load, what))
print()
print('| size | threads | hexes | total wall (s) | total CPU (s) | peak memory (MiB) | hex.vtu (B/hex) | ' +
      ' | '.join('%s wall / CPU (s), peak (MiB)' % n for n in stage_names) + ' |')
print('|---|---:|---:|---:|---:|---:|---:|' + '---:|' * len(stage_names))
for size, threads, rep, st, files in rows:
    hexes = (rep.get('hex') or {}).get('elements')
    cpu = sum(s.get('cpu_s') or 0 for s in st.values())
    cells = []
    for n in stage_names:
        s = st.get(n)
        cells.append('—' if s is None else '%s / %s, %s' % (f(s['wall_s'], 2), f(s.get('cpu_s'), 2), f(s.get('peak_memory_mb'), 0)))
    bph = files.get('hex.vtu', 0) / hexes if hexes else None
    print('| %s | %d | %s | %s | %s | %s | %s | %s |' % (size, threads, hexes, f(rep['timings_s'].get('total')), f(cpu),
          f(rep.get('peak_memory_mb'), 0), f(bph, 1), ' | '.join(cells)))
print()
print('Output sizes (MB):')
print()
names = ['hex.vtu', 'hex.mesh', 'base_complex.vtp', 'patches.xml', 'patches.mfem', 'patches_geopdes.txt', 'patches.vtu', 'patches.h5']
print('| size | threads | ' + ' | '.join(names) + ' |')
print('|---|---:|' + '---:|' * len(names))
for size, threads, rep, st, files in rows:
    print('| %s | %d | %s |' % (size, threads, ' | '.join(f(files[n] / 1e6 if n in files else None, 2) for n in names)))
PY
)"
echo "$table"
[ -n "$out" ] && echo "$table" > "$out"
exit $status
