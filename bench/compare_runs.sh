#!/usr/bin/env bash
# Compares two `hexsweep run` output folders for the issue-19 rule "the
# speed-up changes no number": every mesh and patch file byte for byte (a
# .vtu or .vtp that differs in its bytes, e.g. written with another zlib
# level: array by array, where a Float64 array may equal a Float32 one
# rounded to floats, as hex.vtu's scaled_jacobian since it is stored as
# Float32), and
# report.json / report.html with the run's own measurements (timings_s,
# stage_resources, peak_memory_mb, command_line, hex.untangle.seconds; in the page the spans and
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
def drop_measured(r):
    for k in measured:
        r.pop(k, None)
    # The untangler's own wall time (hex.untangle.seconds).
    u = (r.get('hex') or {}).get('untangle')
    if isinstance(u, dict):
        u.pop('seconds', None)
    return r
def report_json(d):
    return drop_measured(json.load(open(os.path.join(d, 'report.json'))))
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
                r = drop_measured(json.loads(p[:-len('</script')]))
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
def vtu_arrays(path):
    """{(section, name): (type, values)} of a VTK XML file in any of our
    encodings (ascii, appended raw or zlib, header UInt64)."""
    import struct, zlib
    data = open(path, 'rb').read()
    at = data.find(b'<AppendedData')
    head = data[:at if at >= 0 else len(data)].decode()
    blob = data[data.index(b'_', at) + 1:] if at >= 0 else b''
    zipped = 'vtkZLibDataCompressor' in head
    fmt = {'Float64': 'd', 'Float32': 'f', 'Int64': 'q', 'Int32': 'i', 'UInt8': 'B'}
    out, section = {}, ''
    for m in re.finditer(r'<(/?)(\w+)([^>]*?)(/?)>([^<]*)', head):
        close, tag, attrs, empty, text = m.groups()
        if tag != 'DataArray':
            if not close and not empty:
                section = tag
            continue
        if close:
            continue
        at_ = dict(re.findall(r'(\w+)="([^"]*)"', attrs))
        t = at_['type']
        if at_.get('format') == 'ascii':
            vals = [float(x) for x in text.split()]
            if t == 'Float32':
                vals = [struct.unpack('f', struct.pack('f', v))[0] for v in vals]
        else:
            o = int(at_['offset'])
            if zipped:
                nb, _, _ = struct.unpack_from('<3Q', blob, o)
                sizes = struct.unpack_from('<%dQ' % nb, blob, o + 24)
                q, raw = o + 24 + 8 * nb, b''
                for z in sizes:
                    raw += zlib.decompress(blob[q:q + z]); q += z
            else:
                n, = struct.unpack_from('<Q', blob, o)
                raw = blob[o + 8:o + 8 + n]
            vals = list(struct.unpack('<%d%s' % (len(raw) // struct.calcsize(fmt[t]), fmt[t]), raw))
        out[(section, at_.get('Name', ''))] = (t, vals)
    return out
def same_vtu(pa, pb):
    """Byte-identical, or the same arrays where a Float64 array of one holds
    exactly the floats of the other's Float32 array (hex.vtu's scaled_jacobian
    is Float32 since issue 19: the mesh stays exact). Returns (same, note)."""
    import struct
    A, B = vtu_arrays(pa), vtu_arrays(pb)
    if A.keys() != B.keys():
        return False, ''
    notes = []
    for k in A:
        (ta, va), (tb, vb) = A[k], B[k]
        if ta == tb:
            if va != vb:
                return False, ''
            continue
        if {ta, tb} != {'Float64', 'Float32'} or len(va) != len(vb):
            return False, ''
        r = lambda v: struct.unpack('f', struct.pack('f', v))[0] if v == 0 or abs(v) > 1e-38 else v
        if any(r(x) != r(y) for x, y in zip(va, vb)):
            return False, ''
        notes.append(k[1])
    return True, ' (' + ', '.join(notes) + ' Float64 vs Float32: same floats)' if notes else ''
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
    note = ''
    if not (os.path.isfile(pa) and os.path.isfile(pb)):
        pass
    elif n in ('report.json', 'report.html'):
        pass
    else:
        with open(pa, 'rb') as fa, open(pb, 'rb') as fb:
            same = fa.read() == fb.read()
        if not same and n.endswith(('.vtu', '.vtp')):
            same, note = same_vtu(pa, pb)
    print('%-22s %s%s' % (n, 'same' if same else 'DIFFERENT', note))
    ok = ok and same
sys.exit(0 if ok else 1)
PY
