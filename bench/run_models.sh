#!/usr/bin/env bash
# Runs `hexsweep run` on every example model from scratch (into a fresh temporary
# folder) and prints a Markdown results table on stdout, every number read from
# the run's own report.json. Used for docs/results.md and the README table.
#
#   bench/run_models.sh [--extra] [--keep]
#
#   HEXSWEEP=path      the executable (default: ./build/hexsweep of the repository)
#   HEXSWEEP_SURFACES  folder of the local models (default: ../shared/data/surfaces
#                      next to the repository; skipped when missing)
#   HEXSWEEP_CGAL      folder of CGAL's meshes (default: build-data/cgal/meshes,
#                      fetched by scripts/fetch-data.sh from Debian's libcgal-demo)
#   --extra            also try models the sweep does not support yet (bifurcations,
#                      genus, open surfaces) and list the error each one gives
#   --keep             keep the output folders (their path is printed on stderr)
#
# A model whose file is missing is skipped with a note. Runs are sequential
# (the figures are wall times). Needs /usr/bin/python3 (standard library only).
set -uo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
hexsweep="${HEXSWEEP:-$repo/build/hexsweep}"
surfaces="${HEXSWEEP_SURFACES:-$repo/../shared/data/surfaces}"
[ -d "$surfaces" ] && surfaces="$(cd "$surfaces" && pwd)"
cgal="${HEXSWEEP_CGAL:-$repo/build-data/cgal/meshes}"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
extra=0
keep=0
for a in "$@"; do
  case "$a" in
    --extra) extra=1 ;;
    --keep) keep=1 ;;
    -h | --help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "run_models.sh: unknown option $a" >&2; exit 1 ;;
  esac
done
if [ ! -x "$hexsweep" ]; then
  echo "run_models.sh: no hexsweep executable at $hexsweep (build it, or set HEXSWEEP)" >&2
  exit 1
fi
work="$(mktemp -d "${TMPDIR:-/tmp}/hexsweep-models.XXXXXX")"
if [ "$keep" = 1 ]; then echo "run_models.sh: outputs in $work" >&2; else trap 'rm -rf "$work"' EXIT; fi

# name | input file ("" = built-in example) | config (relative to the repository, "" = none)
models=(
  "twisted U-tube (built-in)||"
  "u.off (CGAL)|$cgal/u.off|examples/cgal_u.json"
  "blade.off (local)|$surfaces/blade.off|examples/blade.json"
  "femur.off (local)|$surfaces/femur.off|examples/femur.json"
  "femur.off, automatic (local)|$surfaces/femur.off|"
  "ellipsoid.off, automatic (CGAL)|$cgal/ellipsoid.off|"
  "sphere.off, automatic (CGAL)|$cgal/sphere.off|"
  "cube.off, automatic (CGAL)|$cgal/cube.off|"
  "bear.off, automatic (CGAL)|$cgal/bear.off|"
  "torus.off, one cut (local)|$surfaces/torus.off|examples/torus_cut.json"
  "eight.off, two cuts (CGAL)|$cgal/eight.off|examples/cgal_eight_cuts.json"
  "3holes.off, three cuts (local)|$surfaces/3holes.off|examples/3holes_cuts.json"
)
# Not supported yet or known to fail: each must end with a clear one-line error
# (listed under the table).
unsupported=(
  "blade.off (CGAL)|$cgal/blade.off|"
  "femur.off (CGAL)|$cgal/femur.off|examples/cgal_femur.json"
  "bunny.off (local)|$surfaces/bunny.off|examples/bunny.json"
  "bunny.off body (local)|$surfaces/bunny.off|examples/bunny_body.json"
  "kitten.off (local)|$surfaces/kitten.off|"
  "kitten.off, cut through the tail loop (local)|$surfaces/kitten.off|examples/kitten_cut.json"
  "rockerarm.off (local)|$surfaces/rockerarm.off|"
  "fandisk.off, automatic (CGAL)|$cgal/fandisk.off|"
  "pipe.off (CGAL)|$cgal/pipe.off|"
)
[ "$extra" = 1 ] && models+=("${unsupported[@]}")

rev="$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)"
git -C "$repo" diff --quiet HEAD -- lib tools 2>/dev/null || rev="$rev + uncommitted changes"
cpu="$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')"
mhz="$(grep -m1 'cpu MHz' /proc/cpuinfo | sed 's/.*: //; s/\..*//')"
echo "Machine: $(nproc) cores ($cpu, $mhz MHz), $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo) RAM," \
  "load average $(cut -d' ' -f1 /proc/loadavg) at the start; $("$hexsweep" --version) (source $rev); $(date -u +%Y-%m-%d)."
echo "Times are wall times of sequential runs (report.json timings_s.total)."
echo
echo "| model | exit | input faces | tets | blocks | hexes | hex SJ min / mean | inverted | volume error (%) | input→hex (% diag) | patches certified | deviation max / rms (% diag) | total time (s) | peak memory (MiB) |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
notes=()
i=0
for m in "${models[@]}"; do
  IFS='|' read -r name input config <<<"$m"
  i=$((i + 1))
  if [ -n "$input" ] && [ ! -f "$input" ]; then
    notes+=("$name: skipped, $input not found")
    continue
  fi
  out="$work/model$i"
  args=(run)
  [ -n "$input" ] && args+=("$input")
  [ -n "$config" ] && args+=(-c "$repo/$config")
  args+=(-o "$out")
  echo "run_models.sh: hexsweep ${args[*]}" >&2
  "$hexsweep" --quiet "${args[@]}" >"$work/model$i.out" 2>"$work/model$i.err"
  rc=$?
  if [ ! -f "$out/report.json" ]; then
    echo "| $name | $rc | — | — | — | — | — | — | — | — | — | — | — | — |"
    notes+=("$name: exit $rc: $(tail -n 1 "$work/model$i.err" | sed "s|$work/model$i|OUTDIR|g")")
    continue
  fi
  [ "$rc" = 0 ] || notes+=("$name: exit $rc: $(tail -n 1 "$work/model$i.err" | sed "s|$work/model$i|OUTDIR|g")")
  "$py" - "$name" "$rc" "$out/report.json" <<'EOF'
import json, sys
name, rc, path = sys.argv[1], sys.argv[2], sys.argv[3]
r = json.load(open(path))
def get(*keys):
    v = r
    for k in keys:
        if not isinstance(v, dict) or v.get(k) is None:
            return None
        v = v[k]
    return v
def num(v, fmt):
    return "—" if v is None else format(v, fmt)
def pct(v):
    return "—" if v is None else format(100 * v, ".3g")
sj_min, sj_mean = get("hex", "scaled_jacobian", "min"), get("hex", "scaled_jacobian", "mean")
per = get("patches", "per_patch") or []
cert = sum(1 for p in per if p.get("status") == "certified")
count = get("patches", "count")
cells = [
    name,
    rc,
    num(get("input", "faces"), "d"),
    num(get("tet", "tets"), "d"),
    num(get("base_complex", "components"), "d"),
    num(get("hex", "elements"), "d"),
    "%s / %s" % (num(sj_min, ".3f"), num(sj_mean, ".3f")),
    num(get("hex", "inverted"), "d"),
    pct(get("hex", "fidelity", "volume_error")),
    pct(get("hex", "fidelity", "input_to_hex")),
    "—" if count is None else "%d / %d" % (cert, count),
    "%s / %s" % (pct(get("patches", "surface_deviation", "max_rel")),
                 pct(get("patches", "surface_deviation", "rms_rel"))),
    num(get("timings_s", "total"), ".1f"),
    num(get("peak_memory_mb"), ".0f"),
]
print("| " + " | ".join(cells) + " |")
EOF
done
if [ "${#notes[@]}" -gt 0 ]; then
  echo
  for n in "${notes[@]}"; do echo "- $n"; done
fi
