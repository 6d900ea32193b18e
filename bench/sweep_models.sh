#!/usr/bin/env bash
# Reliability sweep: every model through `hexsweep run` at defaults, each with
# a timeout, and a Markdown table of exit code, time, peak memory and message.
#
#   bench/sweep_models.sh [--repair] [--time-limit S] [--timeout S] [--only REGEX] [--limit N]
#
#   HEXSWEEP=path      the executable (default: ./build/hexsweep of the repository)
#   HEXSWEEP_SURFACES  folder of local models (default: ../shared/data/surfaces
#                      next to the repository; skipped when missing)
#   HEXSWEEP_CGAL      folder of CGAL's meshes (default: build-data/cgal/meshes,
#                      fetched by scripts/fetch-data.sh)
#   --repair           pass --repair to every run
#   --time-limit S     pass --time-limit S to every run (a little under the
#                      timeout, so every run ends by itself: exit 8 before any
#                      hex mesh, else its result)
#   --timeout S        seconds per model (default 60); the run's process group is
#                      then sent SIGTERM, and SIGKILL 5 s later
#   --only REGEX       only models whose file name matches (grep -E)
#   --limit N          only the first N models (sorted by name within each folder)
#
# Every .off, .obj, .stl and .ply file of both folders is a model. The rule the
# sweep checks (its exit status is 1 when a run breaks it):
#   - no crash: the exit code is 0-6 or 8 (docs/exit-codes.md), never a signal, never 7;
#   - no hang: every run ends within the timeout;
#   - no partial output: a run that exits 1 or 6 leaves no output folder, one
#     that exits 2-4 or 8 only its failure report (report.json with `error.code` the
#     exit code, and report.html; docs/report-schema.md), and no run that ended
#     by itself leaves a `.OUT.partial-PID` staging folder.
# Runs killed at the timeout are hangs; their staging folder is expected (the
# next run into the same output removes it, docs/exit-codes.md) and the sweep
# checks that: it runs the next model into the same output folder's parent and
# counts staging folders left when it ends.
# Runs are sequential; run the whole script with `nice -n 10` on a shared machine.
# Needs python3 (standard library only).
set -uo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
hexsweep="${HEXSWEEP:-$repo/build/hexsweep}"
surfaces="${HEXSWEEP_SURFACES:-$repo/../shared/data/surfaces}"
cgal="${HEXSWEEP_CGAL:-$repo/build-data/cgal/meshes}"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
repair=0
time_limit=0
timeout=60
only=""
limit=0
while [ $# -gt 0 ]; do
  case "$1" in
    --repair) repair=1 ;;
    --time-limit) time_limit="$2"; shift ;;
    --timeout) timeout="$2"; shift ;;
    --only) only="$2"; shift ;;
    --limit) limit="$2"; shift ;;
    -h | --help) sed -n '2,34p' "$0"; exit 0 ;;
    *) echo "sweep_models.sh: unknown option $1" >&2; exit 1 ;;
  esac
  shift
done
if [ ! -x "$hexsweep" ]; then
  echo "sweep_models.sh: no hexsweep executable at $hexsweep (build it, or set HEXSWEEP)" >&2
  exit 1
fi
exec "$py" - "$hexsweep" "$repair" "$timeout" "$only" "$limit" "$surfaces" "$cgal" "$time_limit" <<'PYEOF'
import json, os, re, signal, subprocess, sys, tempfile, time, shutil
WRAPPER = """
import os, resource, signal, subprocess, sys
# The timeout's SIGTERM goes to the whole process group: the wrapper outlives
# it to reap hexsweep, so the run is really gone (not a zombie whose PID
# still exists) when the sweep goes on. Handlers reset on exec: hexsweep gets
# the default action.
signal.signal(signal.SIGTERM, lambda *a: None)
r = subprocess.call(sys.argv[2:])
open(sys.argv[1], "w").write(str(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss))
if r < 0:
    signal.signal(-r, signal.SIG_DFL)
    os.kill(os.getpid(), -r)
sys.exit(r)
"""
hexsweep, repair, timeout, only, limit, surfaces, cgal, time_limit = sys.argv[1:]
repair, timeout, limit, time_limit = repair == "1", float(timeout), int(limit), float(time_limit)
exts = (".off", ".obj", ".stl", ".ply")
models = []
for label, folder in (("local", surfaces), ("CGAL", cgal)):
    if not os.path.isdir(folder):
        print(f"sweep_models.sh: {folder} not found, skipped", file=sys.stderr)
        continue
    for f in sorted(os.listdir(folder)):
        if f.lower().endswith(exts) and (not only or re.search(only, f)):
            models.append((label, os.path.join(folder, f)))
if limit > 0:
    models = models[:limit]
work = tempfile.mkdtemp(prefix="hexsweep-sweep.")
# The table is printed row by row (flushed), so a sweep stopped part-way
# still leaves the rows it measured.
print(f"Reliability sweep: {len(models)} models, `hexsweep run` at defaults{' with --repair' if repair else ''}"
      f"{f' --time-limit {time_limit:g}' if time_limit > 0 else ''}, "
      f"timeout {timeout:g} s per model; {time.strftime('%Y-%m-%d', time.gmtime())}.")
print()
print("| model | source | result | time (s) | peak memory (MiB) | last stderr line | rule broken |")
print("|---|---|---|---:|---:|---|---|", flush=True)
rows, problems = [], []
counts = {}
for i, (label, path) in enumerate(models):
    out = os.path.join(work, "out")  # one output path: a killed run's staging folder must be cleaned by the next
    shutil.rmtree(out, ignore_errors=True)
    args = [hexsweep, "--quiet", "run", path, "-o", out] + (["--repair"] if repair else [])
    if time_limit > 0:
        args += ["--time-limit", f"{time_limit:g}"]
    print(f"sweep_models.sh: [{i + 1}/{len(models)}] {' '.join(args[1:])}", file=sys.stderr, flush=True)
    # A small wrapper reports the run's peak memory (its children's maximum
    # resident set, TetGen's child process included) and passes the exit
    # status (or the signal) on.
    rss_file = os.path.join(work, "rss")
    if os.path.exists(rss_file):
        os.remove(rss_file)
    args = [sys.executable, "-c", WRAPPER, rss_file] + args
    t0 = time.monotonic()
    p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    hung = False
    try:
        err = p.communicate(timeout=timeout)[1]
    except subprocess.TimeoutExpired:
        hung = True
        os.killpg(p.pid, signal.SIGTERM)
        try:
            err = p.communicate(timeout=5)[1]
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            err = p.communicate()[1]
    seconds = time.monotonic() - t0
    rc = p.returncode
    try:
        peak = "%.0f" % (int(open(rss_file).read()) / 1024.0)
    except (OSError, ValueError):
        peak = "—"  # killed before it could say
    msg = (err.decode("utf-8", "replace").strip().splitlines() or [""])[-1]
    msg = msg.replace(work, "TMP").replace("|", "\\|")
    if len(msg) > 220:
        msg = msg[:217] + "..."
    left = [d for d in os.listdir(work) if d.startswith(".out.partial-")]
    # A killed run's wrapper dies with it; the staging folder belongs to hexsweep.
    verdict = []
    if hung:
        verdict.append("hang (killed at the timeout)")
    elif rc < 0:
        verdict.append(f"crash (signal {-rc})")
    elif rc == 7:
        verdict.append("internal error (exit 7)")
    elif rc > 8:
        verdict.append(f"unknown exit {rc}")
    if not hung and left:
        verdict.append("staging folder left: " + ", ".join(left))
    if not hung and rc in (1, 6) and os.path.exists(out):
        verdict.append("output folder written by a failed run")
    if not hung and rc in (2, 3, 4, 8):
        files = sorted(os.listdir(out)) if os.path.isdir(out) else []
        if files != ["report.html", "report.json"]:
            verdict.append("failure report missing or other files written: " + ", ".join(files))
        else:
            try:
                with open(os.path.join(out, "report.json")) as f:
                    code = (json.load(f).get("error") or {}).get("code")
            except (OSError, ValueError):
                code = None
            if code != rc:
                verdict.append(f"failure report error.code {code} for exit {rc}")
    if hung and left:
        # The next run into the same output must remove it: check right away
        # with a run that fails fast (an input that does not exist).
        subprocess.run([hexsweep, "--quiet", "run", os.path.join(work, "missing.off"), "-o", out],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        still = [d for d in os.listdir(work) if d.startswith(".out.partial-")]
        if still:
            verdict.append("stale staging folder not removed by the next run")
    key = "timeout" if hung else (f"signal {-rc}" if rc < 0 else f"exit {rc}")
    counts[key] = counts.get(key, 0) + 1
    rows.append((os.path.basename(path), label, key, seconds, peak, msg, "; ".join(verdict)))
    print(f"| {rows[-1][0]} | {label} | {key} | {seconds:.1f} | {peak} | {msg} | {'; '.join(verdict) or '—'} |",
          flush=True)
    if verdict:
        problems.append(f"{os.path.basename(path)} ({label}): " + "; ".join(verdict))
shutil.rmtree(work, ignore_errors=True)
print()
print("Results: " + ", ".join(f"{k}: {v}" for k, v in sorted(counts.items())))
print(f"Rule broken by {len(problems)} run(s)" + (":" if problems else "."))
for p in problems:
    print(f"- {p}")
sys.exit(1 if problems else 0)
PYEOF
