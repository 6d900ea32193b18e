#!/usr/bin/env python3
"""Summary of a batch run: one row per model, from each job's job.json and
report.json (docs/report-schema.md), as DIR/summary.csv, summary.md and a
self-contained summary.html.

Usage: summarize.py --outdir DIR --manifest MODELS.csv DIR/NAME/job.json ...

Input:  the job records written by run_job.py (exit code, one-line message,
        wall time) and, where the run wrote one, DIR/NAME/report.json.
Output: DIR/summary.csv  machine-readable, report units (fractions, s, MiB),
                         empty cells for what was not computed;
        DIR/summary.md   a Markdown table (percentages) plus one line per
                         non-zero exit with its message;
        DIR/summary.html one page: the table (sortable by clicking a
                         heading, links to each report.html), histograms of
                         the exit codes and of the minimum scaled Jacobian.
        Each file is written to a temporary name and renamed.
Exit:   0, or 1 with one line naming the file that could not be read.

A model without a fresh report.json (the run stopped before writing one,
or an older one is left from an earlier run) gets its exit code and message
and no figures: nothing is shown that this run did not compute.
"""
import argparse
import csv
import html
import io
import json
import math
import os
import sys

EXIT_NAMES = {0: "success", 1: "usage", 2: "bad input", 3: "bad config", 4: "unsupported topology",
              5: "quality failure", 6: "output error", 7: "internal error"}

# (key, CSV heading, Markdown/HTML heading, kind); kind says how to show it.
COLUMNS = [
    ("name", "name", "model", "text"),
    ("exit_code", "exit_code", "exit", "int"),
    ("faces", "input_faces", "input faces", "int"),
    ("tets", "tets", "tets", "int"),
    ("blocks", "blocks", "blocks", "int"),
    ("hexes", "hexes", "hexes", "int"),
    ("sj_min", "sj_min", "hex SJ min", "num"),
    ("sj_mean", "sj_mean", "hex SJ mean", "num"),
    ("inverted", "inverted", "inverted", "int"),
    ("volume_error", "volume_error", "volume error (%)", "pct"),
    ("input_to_hex", "input_to_hex", "input→hex (% diag)", "pct"),
    ("patches_certified", "patches_certified", "patches certified", "int"),
    ("patches", "patches", "patches", "int"),
    ("deviation_max", "deviation_max", "deviation max (% diag)", "pct"),
    ("time_s", "time_s", "time (s)", "sec"),
    ("peak_memory_mb", "peak_memory_mb", "peak memory (MiB)", "mem"),
    ("wall_s", "job_wall_s", "job wall (s)", "sec"),
    ("attempt", "attempts", "attempts", "int"),
    ("message", "message", "message", "text"),
    ("report", "report", "report", "link"),
]


class SummaryError(Exception):
    pass


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise SummaryError(f"{path}: cannot read ({e.strerror})")
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise SummaryError(f"{path}: not valid JSON ({e})")


def dig(obj, *keys):
    """obj[k1][k2]...; None where a section is null or missing (not computed)."""
    for k in keys:
        if not isinstance(obj, dict) or obj.get(k) is None:
            return None
        obj = obj[k]
    return obj


def row_from(job_path, outdir):
    job = read_json(job_path)
    for key in ("name", "exit_code", "wall_s", "attempt"):
        if key not in job:
            raise SummaryError(f"{job_path}: no '{key}' (not a job record of workflow/scripts/run_job.py)")
    row = {k: None for k, *_ in COLUMNS}
    row.update(name=job["name"], exit_code=job["exit_code"], message=job.get("message"), wall_s=job["wall_s"],
               attempt=job["attempt"], stale_report=bool(job.get("stale_report")))
    if job.get("report"):
        report_path = os.path.join(os.path.dirname(job_path), job["report"])
        rep = read_json(report_path)
        if rep.get("schema") != "hexsweep-report":
            raise SummaryError(f"{report_path}: not a hexsweep report (schema '{rep.get('schema')}')")
        row.update(
            faces=dig(rep, "input", "faces"),
            tets=dig(rep, "tet", "tets"),
            blocks=dig(rep, "base_complex", "components"),
            hexes=dig(rep, "hex", "elements"),
            sj_min=dig(rep, "hex", "scaled_jacobian", "min"),
            sj_mean=dig(rep, "hex", "scaled_jacobian", "mean"),
            inverted=dig(rep, "hex", "inverted"),
            volume_error=dig(rep, "hex", "fidelity", "volume_error"),
            input_to_hex=dig(rep, "hex", "fidelity", "input_to_hex"),
            patches_certified=dig(rep, "patches", "certified"),
            patches=dig(rep, "patches", "count"),
            deviation_max=dig(rep, "patches", "surface_deviation", "max_rel"),
            time_s=dig(rep, "timings_s", "total"),
            peak_memory_mb=dig(rep, "peak_memory_mb"),
        )
        html_page = os.path.join(os.path.dirname(job_path), "report.html")
        if os.path.isfile(html_page):
            row["report"] = os.path.relpath(html_page, outdir)
    return row


def fmt(value, kind, missing="—"):
    """Human form (Markdown/HTML): 3 significant digits, percentages for fractions."""
    if value is None:
        return missing
    if kind in ("int", "text", "link"):
        return str(value)
    if kind == "pct":
        value = 100 * value
    if kind == "mem":
        return f"{value:.0f}"
    if kind == "sec":
        return f"{value:.1f}"
    return f"{value:.3g}"


def write_atomic(path, text):
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(text)
    os.replace(tmp, path)


def render_csv(rows):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([c[1] for c in COLUMNS])
    for r in rows:
        w.writerow(["" if r[k] is None else (repr(r[k]) if isinstance(r[k], float) else r[k]) for k, *_ in COLUMNS])
    return buf.getvalue()


def plural(n, word):
    return f"{n} {word}" + ("" if n == 1 else "s")


def md_cell(text):
    return text.replace("|", "\\|").replace("\n", " ")


def render_md(rows, manifest):
    cols = [c for c in COLUMNS if c[0] not in ("message", "report")]
    out = [f"# Batch summary: {plural(len(rows), 'model')} from `{manifest}`", ""]
    counts = exit_counts(rows)
    out.append("Exit codes: " + ", ".join(f"{c} ({EXIT_NAMES.get(c, 'killed' if c > 128 else 'other')}) × {n}"
                                         for c, n in sorted(counts.items())) + ".")
    out.append("")
    out.append("| " + " | ".join(c[2] for c in cols) + " |")
    out.append("|" + "|".join("---" if c[3] == "text" else "---:" for c in cols) + "|")
    for r in rows:
        out.append("| " + " | ".join(md_cell(fmt(r[k], kind)) for k, _, _, kind in cols) + " |")
    out.append("")
    for r in rows:
        if r["exit_code"] != 0 and r["message"]:
            out.append(f"- {r['name']}: exit {r['exit_code']}: {md_cell(r['message'])}")
        if r["stale_report"]:
            out.append(f"- {r['name']}: an older report.json in its folder was not written by this run; not used")
    out.append("")
    out.append("SJ: Verdict scaled Jacobian of the hexes; volume error and input→hex compare the hex mesh with "
               "the input; deviation: outer patch faces against the input (docs/report-schema.md). "
               "Time: the run's timings_s.total; job wall: the whole job including start-up. "
               "Exit codes: docs/exit-codes.md.")
    return "\n".join(out) + "\n"


def exit_counts(rows):
    counts = {}
    for r in rows:
        counts[r["exit_code"]] = counts.get(r["exit_code"], 0) + 1
    return counts


def svg_bars(labels, counts, title, xlabel):
    """A small inline SVG bar chart; labels and counts in the same order."""
    w, h, left, bottom, top = 420, 210, 34, 44, 36
    n = max(len(counts), 1)
    peak = max(counts + [1])
    bw = (w - left - 8) / n
    parts = [f'<svg class="hist" width="{w}" height="{h}" viewBox="0 0 {w} {h}" role="img" '
             f'aria-label="{html.escape(title)}"><title>{html.escape(title)}</title>',
             f'<text x="{w / 2}" y="14" text-anchor="middle" class="t">{html.escape(title)}</text>',
             f'<line x1="{left}" y1="{h - bottom}" x2="{w - 4}" y2="{h - bottom}" stroke="#444"/>']
    for i, (label, c) in enumerate(zip(labels, counts)):
        bh = (h - bottom - top) * c / peak
        x = left + i * bw
        parts.append(f'<rect x="{x + 2:.1f}" y="{h - bottom - bh:.1f}" width="{max(bw - 4, 1):.1f}" '
                     f'height="{bh:.1f}" fill="#4a78b5"><title>{html.escape(label)}: {c}</title></rect>')
        if c:
            parts.append(f'<text x="{x + bw / 2:.1f}" y="{h - bottom - bh - 3:.1f}" text-anchor="middle">{c}</text>')
        parts.append(f'<text x="{x + bw / 2:.1f}" y="{h - bottom + 13}" text-anchor="middle">'
                     f'{html.escape(label)}</text>')
    parts.append(f'<text x="{w / 2}" y="{h - 6}" text-anchor="middle">{html.escape(xlabel)}</text></svg>')
    return "".join(parts)


def sj_histogram(rows, bins=10):
    """Models per bin of the minimum hex scaled Jacobian over [-1, 1]."""
    counts = [0] * bins
    for r in rows:
        v = r["sj_min"]
        if v is None or not math.isfinite(v):
            continue
        counts[min(bins - 1, max(0, int((v + 1) / 2 * bins)))] += 1
    labels = [f"{-1 + 2 * i / bins:.1f}" for i in range(bins)]
    return labels, counts


PAGE_STYLE = """
body{font-family:system-ui,sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;font-size:13px}
th,td{border:1px solid #ccc;padding:3px 6px}
th{background:#eef;cursor:pointer;user-select:none;position:sticky;top:0}
td.n{text-align:right;font-variant-numeric:tabular-nums}
tr.bad td{background:#fff3f0}
.hist text{font-size:11px}.hist .t{font-size:13px;font-weight:600}
.charts{display:flex;flex-wrap:wrap;gap:2em;margin:1em 0}
td.msg{max-width:40em;font-size:12px}
"""

# Sorting: numbers by data-value (missing values last), text by content.
PAGE_SCRIPT = """
document.querySelectorAll('#summary th').forEach(function (th, col) {
  th.addEventListener('click', function () {
    var body = document.querySelector('#summary tbody');
    var rows = Array.from(body.rows);
    var asc = th.dataset.dir !== 'asc';
    document.querySelectorAll('#summary th').forEach(function (h) { delete h.dataset.dir; });
    th.dataset.dir = asc ? 'asc' : 'desc';
    rows.sort(function (a, b) {
      var x = a.cells[col], y = b.cells[col];
      var xv = x.dataset.value, yv = y.dataset.value;
      if (xv !== undefined || yv !== undefined) {
        if (xv === undefined || xv === '') return 1;
        if (yv === undefined || yv === '') return -1;
        return asc ? xv - yv : yv - xv;
      }
      return asc ? x.textContent.localeCompare(y.textContent) : y.textContent.localeCompare(x.textContent);
    });
    rows.forEach(function (r) { body.appendChild(r); });
  });
});
"""


def render_html(rows, manifest):
    e = html.escape
    counts = exit_counts(rows)
    codes = sorted(counts)
    exit_svg = svg_bars([str(c) for c in codes], [counts[c] for c in codes],
                        "models per exit code", "exit code (docs/exit-codes.md)")
    labels, sj_counts = sj_histogram(rows)
    without = sum(1 for r in rows if r["sj_min"] is None)
    sj_svg = svg_bars(labels, sj_counts, "models per minimum hex scaled Jacobian", "min SJ (bin start)")
    head = "".join(f'<th data-col="{e(k)}">{e(label)}</th>' for k, _, label, _ in COLUMNS)
    body = []
    for r in rows:
        cells = []
        for k, _, _, kind in COLUMNS:
            v = r[k]
            if kind == "link":
                cells.append(f'<td><a href="{e(v)}">report</a></td>' if v else "<td>—</td>")
            elif kind == "text":
                cls = ' class="msg"' if k == "message" else ""
                cells.append(f"<td{cls}>{e(v or ('' if k == 'message' else '—'))}</td>")
            else:
                dv = "" if v is None else repr(v)
                cells.append(f'<td class="n" data-value="{e(dv)}">{e(fmt(v, kind))}</td>')
        cls = ' class="bad"' if r["exit_code"] != 0 else ""
        body.append(f"<tr{cls} data-name=\"{e(r['name'])}\">" + "".join(cells) + "</tr>")
    legend = ", ".join(f"{c} {EXIT_NAMES[c]}" for c in sorted(EXIT_NAMES))
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>hexsweep batch summary</title>
<style>{PAGE_STYLE}</style></head>
<body>
<h1>hexsweep batch summary</h1>
<p>{plural(len(rows), 'model')} from <code>{e(manifest)}</code>; {counts.get(0, 0)} with exit 0.
Exit codes: {e(legend)}; above 128: killed by a signal (128 + signal).</p>
<div class="charts">{exit_svg}{sj_svg}</div>
<p>Models without a hex mesh ({without}) are not in the scaled Jacobian histogram.
Click a heading to sort. Percentages: volume error of the hex mesh, distances as % of the input's
bounding-box diagonal (docs/report-schema.md).</p>
<table id="summary"><thead><tr>{head}</tr></thead>
<tbody>
{chr(10).join(body)}
</tbody></table>
<script>{PAGE_SCRIPT}</script>
</body></html>
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--outdir", required=True)
    ap.add_argument("--manifest", required=True)
    ap.add_argument("jobs", nargs="+", help="job.json files, in manifest order")
    a = ap.parse_args()
    try:
        rows = [row_from(p, a.outdir) for p in a.jobs]
    except SummaryError as err:
        print(f"summary: {err}", file=sys.stderr)
        return 1
    write_atomic(os.path.join(a.outdir, "summary.csv"), render_csv(rows))
    write_atomic(os.path.join(a.outdir, "summary.md"), render_md(rows, a.manifest))
    write_atomic(os.path.join(a.outdir, "summary.html"), render_html(rows, a.manifest))
    return 0


if __name__ == "__main__":
    sys.exit(main())
