#!/usr/bin/env bash
# Compares two `hexsweep run` output folders for the issue-19 rule "the
# speed-up changes no number": every mesh and patch file byte for byte, and
# report.json / report.html with the run's own measurements (timings_s,
# stage_resources, peak_memory_mb, command_line; in the page the spans and
# shares of those keys and the chart of seconds per stage) left out.
#
#   bench/compare_runs.sh DIR_A DIR_B
#
# Prints one line per file ("same" or "DIFFERENT"); exit status 0 when all
# files agree, 1 otherwise (2: a folder is missing). Needs python3 (standard
# library only).
set -uo pipefail
if [ $# -ne 2 ] || [ ! -d "$1" ] || [ ! -d "$2" ]; then
  echo "usage: bench/compare_runs.sh DIR_A DIR_B (two hexsweep run output folders)" >&2
  exit 2
fi
py=/usr/bin/python3
[ -x "$py" ] || py=python3
exec "$py" - "$1" "$2" <<'PY'
import json, os, re, sys
a, b = sys.argv[1], sys.argv[2]
measured = ('timings_s', 'stage_resources', 'peak_memory_mb', 'command_line')
def report_json(d):
    r = json.load(open(os.path.join(d, 'report.json')))
    for k in measured:
        r.pop(k, None)
    return r
def report_html(d):
    page = open(os.path.join(d, 'report.html'), encoding='utf-8').read()
    # The chart of seconds per stage is all measurement.
    page = re.sub(r'<svg class="chart"[^>]*>\s*<title>seconds per stage</title>.*?</svg>', '<measured chart>', page,
                  flags=re.S)
    cmd = json.load(open(os.path.join(d, 'report.json'))).get('command_line') or []
    if cmd:
        page = page.replace(' '.join(cmd), '<command line>')
    out, mask_next = [], False
    for p in page.split('>'):
        if p.startswith('{"') and p.endswith('</script'):  # the embedded report.json
            try:
                r = json.loads(p[:-len('</script')])
                for k in measured:
                    r.pop(k, None)
                out.append(json.dumps(r, sort_keys=True))
                continue
            except ValueError:
                pass
        if re.search(r'data-key="(timings_s|stage_resources|peak_memory_mb)', p):
            out.append('<measured'); mask_next = True
        elif mask_next or re.fullmatch(r'\s*[\d.]+ %</td', p):
            out.append('<measured' if mask_next else '<share'); mask_next = False
        else:
            out.append(p)
    return out
names = sorted(set(os.listdir(a)) | set(os.listdir(b)))
ok = True
for n in names:
    pa, pb = os.path.join(a, n), os.path.join(b, n)
    if not (os.path.isfile(pa) and os.path.isfile(pb)):
        same = False
    elif n == 'report.json':
        same = report_json(a) == report_json(b)
    elif n == 'report.html':
        same = report_html(a) == report_html(b)
    else:
        with open(pa, 'rb') as fa, open(pb, 'rb') as fb:
            same = fa.read() == fb.read()
    print('%-22s %s' % (n, 'same' if same else 'DIFFERENT'))
    ok = ok and same
sys.exit(0 if ok else 1)
PY
