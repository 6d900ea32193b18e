#!/usr/bin/env bash
# Wall time of the batch workflow (workflow/Snakefile) over the example models
# of examples/README.md on N local cores, against running the same models one
# after another with plain `hexsweep run`; checks that both give the same exit
# code per model and that the summary's figures are those of each report.json.
# Used for docs/batch.md.
#
#   bench/batch_speedup.sh [CORES]        (default 2)
#
#   HEXSWEEP=path      the executable (default: ./build/hexsweep of the repository)
#   HEXSWEEP_SURFACES  folder of the local models (default: ../shared/data/surfaces
#                      next to the repository; rows whose file is missing end with exit 2)
#   HEXSWEEP_CGAL      folder of CGAL's meshes (default: build-data/cgal/meshes)
#
# Sequential runs use hexsweep's default threads (all cores), as a user would
# run them by hand; the workflow runs CORES jobs at once with one thread each.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
cores="${1:-2}"
hexsweep="${HEXSWEEP:-$repo/build/hexsweep}"
surfaces="${HEXSWEEP_SURFACES:-$repo/../shared/data/surfaces}"
cgal="${HEXSWEEP_CGAL:-$repo/build-data/cgal/meshes}"
[ -x "$hexsweep" ] || { echo "batch_speedup.sh: no hexsweep at $hexsweep (build it, or set HEXSWEEP)" >&2; exit 1; }
command -v snakemake >/dev/null || { echo "batch_speedup.sh: snakemake not installed" >&2; exit 1; }
work="$(mktemp -d "${TMPDIR:-/tmp}/hexsweep-batch.XXXXXX")"
trap 'rm -rf "$work"' EXIT

# The rows of examples/README.md (workflow/examples.csv with this machine's paths).
cat > "$work/models.csv" <<EOF
name,input,config,options
twisted_u_tube,,,
cgal_u,$cgal/u.off,$repo/examples/cgal_u.json,
femur,$surfaces/femur.off,$repo/examples/femur.json,
blade,$surfaces/blade.off,$repo/examples/blade.json,
bunny_body,$surfaces/bunny.off,$repo/examples/bunny_body.json,
bunny,$surfaces/bunny.off,$repo/examples/bunny.json,
cgal_femur,$cgal/femur.off,$repo/examples/cgal_femur.json,
EOF

now() { date +%s.%N; }
echo "Machine: $(nproc) cores, load average $(cut -d' ' -f1 /proc/loadavg) at the start; $("$hexsweep" --version); $(date -u '+%Y-%m-%d %H:%M UTC')."

# 1. One after another.
t0=$(now)
declare -A seq_exit
while IFS=, read -r name input config _; do
  [ "$name" = name ] && continue
  args=(run)
  [ -n "$input" ] && args+=("$input")
  [ -n "$config" ] && args+=(-c "$config")
  set +e
  "$hexsweep" "${args[@]}" -o "$work/seq/$name" --quiet 2> "$work/seq-$name.err" > /dev/null
  seq_exit[$name]=$?
  set -e
done < "$work/models.csv"
t1=$(now)

# 2. The workflow on $cores cores.
(cd "$work" && snakemake -s "$repo/workflow/Snakefile" --cores "$cores" --quiet \
  --config manifest=models.csv outdir=batch hexsweep="$hexsweep" > snakemake.log 2>&1) ||
  { echo "batch_speedup.sh: the workflow failed:" >&2; tail -20 "$work/snakemake.log" >&2; exit 1; }
t2=$(now)

# 3. Same exit codes; summary figures equal to each report.json.
python3 - "$work" "${!seq_exit[@]}" -- "${seq_exit[@]}" <<'EOF'
import csv, json, os, sys
work = sys.argv[1]
sep = sys.argv.index("--")
seq = dict(zip(sys.argv[2:sep], map(int, sys.argv[sep + 1:])))
rows = list(csv.DictReader(open(os.path.join(work, "batch", "summary.csv"))))
assert [r["name"] for r in rows] == [l.split(",")[0] for l in open(os.path.join(work, "models.csv"))][1:], "order"
for r in rows:
    name = r["name"]
    assert int(r["exit_code"]) == seq[name], f"{name}: workflow exit {r['exit_code']}, sequential {seq[name]}"
    path = os.path.join(work, "batch", name, "report.json")
    if r["report"]:
        rep = json.load(open(path))
        for col, keys in [("hexes", ("hex", "elements")), ("sj_min", ("hex", "scaled_jacobian", "min")),
                          ("blocks", ("base_complex", "components")), ("time_s", ("timings_s", "total"))]:
            v = rep
            for k in keys:
                v = v[k]
            assert float(r[col]) == float(v), f"{name}: {col} {r[col]} != {v}"
print("| model | exit | hexes | hex SJ min | time in the workflow (s) |")
print("|---|---:|---:|---:|---:|")
for r in rows:
    print(f"| {r['name']} | {r['exit_code']} | {r['hexes'] or '—'} | {r['sj_min'] and format(float(r['sj_min']), '.3g') or '—'} "
          f"| {r['time_s'] and format(float(r['time_s']), '.1f') or '—'} |")
print("summary.csv agrees with every report.json and with the sequential exit codes")
EOF
python3 -c "
import sys
seq, wf = float(sys.argv[2]) - float(sys.argv[1]), float(sys.argv[3]) - float(sys.argv[2])
print(f'sequential: {seq:.1f} s; workflow on $cores cores: {wf:.1f} s (Snakemake start-up and summary included); speed-up {seq / wf:.2f}x')
" "$t0" "$t1" "$t2"
