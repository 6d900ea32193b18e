#!/usr/bin/env bash
# The automatic sweep design measured on real models: `hexsweep run MODEL` at
# defaults (no config), then optionally the run again with the sweep.json it
# wrote (`-c`), to time the search against a run of the winning design and to
# check that the design reproduces the mesh. Prints a Markdown table on
# stdout, every figure read from the runs' report.json (docs/report-schema.md).
#
#   bench/automatic_models.sh [--rerun] [--timeout S] MODEL...
#
#   HEXSWEEP=path   the executable (default: ./build/hexsweep of the repository)
#   --rerun         also run each model with its sweep.json; columns "winner
#                   run (s)", "ratio" (automatic / winner wall time) and "same
#                   hex.vtu" (byte-identical mesh files)
#   --timeout S     seconds per run (default 900); a run killed at the timeout
#                   is listed with exit "timeout"
#   --keep DIR      keep the output folders and logs in DIR (default: a
#                   temporary folder, removed at the end)
#
# Runs are sequential and niced; wall times depend on the machine's load.
# Needs python3 (standard library only).
set -uo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
hexsweep="${HEXSWEEP:-$repo/build/hexsweep}"
rerun=0
timeout=900
keep=""
models=()
while [ $# -gt 0 ]; do
  case "$1" in
    --rerun) rerun=1 ;;
    --timeout) timeout="$2"; shift ;;
    --keep) keep="$2"; shift ;;
    -h | --help) sed -n '2,20p' "$0"; exit 0 ;;
    *) models+=("$1") ;;
  esac
  shift
done
if [ -n "$keep" ]; then
  mkdir -p "$keep" && work="$(cd "$keep" && pwd)"
else
  work="$(mktemp -d "${TMPDIR:-/tmp}/hexsweep-automatic.XXXXXX")"
  trap 'rm -rf "$work"' EXIT
fi
echo "| model | exit | hexes | blocks | inverted | SJ min / mean | volume error (%) | input→hex (%) | patches certified | candidates ranked / tried | winner | automatic (s) | winner run (s) | ratio | same hex.vtu |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---|"
for m in "${models[@]}"; do
  name="$(basename "$m")"
  out="$work/$name"
  mkdir -p "$out"
  t0=$(date +%s.%N)
  timeout -k 5 "$timeout" nice -n 10 "$hexsweep" run "$m" -o "$out/auto" --quiet > "$out.log" 2>&1
  code=$?
  t1=$(date +%s.%N)
  [ $code = 124 ] && code=timeout
  rcode="" ; t2="$t1"; t3="$t1"
  if [ "$rerun" = 1 ] && [ -f "$out/auto/sweep.json" ]; then
    t2=$(date +%s.%N)
    timeout -k 5 "$timeout" nice -n 10 "$hexsweep" run "$m" -c "$out/auto/sweep.json" -o "$out/again" --quiet > "$out.again.log" 2>&1
    rcode=$?
    t3=$(date +%s.%N)
  fi
  python3 - "$name" "$code" "$out" "$t0" "$t1" "$t2" "$t3" "$rerun" "$rcode" <<'PY'
import json, os, sys, filecmp
name, code, out, t0, t1, t2, t3, rerun, rcode = sys.argv[1:]
def load(p):
    try:
        return json.load(open(p))
    except Exception:
        return None
r = load(os.path.join(out, "auto", "report.json"))
def f(x, d=3):
    return "—" if x is None else f"{x:.{d}g}"
cells = [name, code]
if r and r.get("hex"):
    h, b, p = r["hex"], r.get("base_complex") or {}, r.get("patches") or {}
    fid = h.get("fidelity") or {}
    cert = sum(1 for e in p.get("per_patch", []) if e.get("status") == "certified")
    cells += [str(h["elements"]), str(b.get("components", "—")), str(h["inverted"]),
              f(h["scaled_jacobian"]["min"]) + " / " + f(h["scaled_jacobian"]["mean"]),
              f(100 * fid["volume_error"]) if fid.get("volume_error") is not None else "—",
              f(100 * fid["input_to_hex"]) if fid.get("input_to_hex") is not None else "—",
              f"{cert} / {p.get('count', 0)}"]
else:
    msg = (r or {}).get("error") or {}
    cells += ["—"] * 7
a = (r or {}).get("automatic_search")
if a:
    ranked = sum(1 for c in a["candidates"] if c["status"] == "ranked")
    tried = sum(1 for c in a["candidates"] if c["status"] != "not tried")
    cells += [f"{ranked} / {tried}", a["winner"]]
else:
    cells += ["—", "—"]
auto_s = float(t1) - float(t0)
cells.append(f"{auto_s:.1f}")
if rerun == "1" and rcode != "":
    again_s = float(t3) - float(t2)
    same = filecmp.cmp(os.path.join(out, "auto", "hex.vtu"), os.path.join(out, "again", "hex.vtu"), shallow=False) \
        if os.path.exists(os.path.join(out, "again", "hex.vtu")) and os.path.exists(os.path.join(out, "auto", "hex.vtu")) else None
    cells += [f"{again_s:.1f}" + ("" if rcode == code else f" (exit {rcode})"), f"{auto_s / again_s:.2f}",
              "—" if same is None else ("yes" if same else "no")]
else:
    cells += ["—", "—", "—"]
print("| " + " | ".join(cells) + " |")
err = (r or {}).get("error")
if err:
    print(f"<!-- {name}: {err['message']} -->", file=sys.stderr)
PY
done
