#include "report/report_page_assets.h"

namespace hexsweep {

const char* report_page_css() {
  return R"CSS(
:root{--fg:#1d2430;--muted:#6b7280;--line:#d9dee7;--bg:#f6f7fb;--card:#fff;--good:#137a3a;--bad:#b42318;--warn:#a15c00;--accent:#2f5fb3}
*{box-sizing:border-box}
body{margin:0;font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:var(--fg);background:var(--bg)}
header{padding:18px 28px 8px;background:#fff;border-bottom:1px solid var(--line)}
h1{margin:0;font-size:22px}
h2{font-size:17px;margin:0 0 10px}
.subtitle{margin:2px 0 8px;color:var(--muted)}
main{padding:16px 28px;max-width:1400px}
section{background:var(--card);border:1px solid var(--line);border-radius:8px;padding:14px 16px;margin:0 0 16px}
section.cards{display:grid;grid-template-columns:repeat(auto-fill,minmax(165px,1fr));gap:10px;background:none;border:none;padding:0}
.card{background:var(--card);border:1px solid var(--line);border-left:4px solid var(--accent);border-radius:8px;padding:10px 12px}
.card.good{border-left-color:var(--good)}
.card.bad{border-left-color:var(--bad)}
.card .label{color:var(--muted);font-size:12px;text-transform:uppercase;letter-spacing:.03em}
.card .value{font-size:24px;font-weight:600;margin-top:2px;font-variant-numeric:tabular-nums}
.card .value .nc{font-size:15px}
.card .note{color:var(--muted);font-size:12px}
.nc,.muted{color:var(--muted);font-style:italic}
.figure-row{display:flex;flex-wrap:wrap;gap:12px}
figure{margin:0;flex:1 1 420px;max-width:520px}
figcaption{color:var(--muted);font-size:12px;text-align:center}
svg.view{width:100%;height:auto;background:linear-gradient(#fbfcfe,#eef1f6);border:1px solid var(--line);border-radius:6px}
svg.chart{width:100%;height:auto}
svg text{font:11px system-ui,"DejaVu Sans",sans-serif;fill:var(--fg)}
svg .chart-title{font-size:12px;font-weight:600}
svg .tick,svg .axis-label{fill:var(--muted)}
svg .count{font-size:10px}
svg .axis{stroke:#9aa3b2;stroke-width:1}
svg .bar{fill:#4f7cc9}
svg .bar.bad{fill:var(--bad)}
svg .block-edge{fill:none;stroke:#111;stroke-width:1.3;stroke-linecap:round}
svg .singular-edge{fill:none;stroke:#d4202a;stroke-width:2;stroke-linecap:round}
svg .hidden{stroke-width:.8;stroke-opacity:.3;stroke-dasharray:3 2}
.key-block{font-weight:600;color:#111}
.key-singular{font-weight:600;color:#d4202a}
table{border-collapse:collapse;font-variant-numeric:tabular-nums}
table.data{width:100%;max-width:1000px}
table.data th,table.data td{border-bottom:1px solid var(--line);padding:4px 8px;text-align:right}
table.data .l{text-align:left}
table.data thead th{background:#f0f3f8;position:sticky;top:0}
table.sortable thead th{cursor:pointer;user-select:none}
table.sortable thead th[aria-sort=ascending]::after{content:" \25B2"}
table.sortable thead th[aria-sort=descending]::after{content:" \25BC"}
table.summary th{text-align:left;font-weight:normal;color:var(--muted);padding:3px 14px 3px 0}
table.summary td{padding:3px 0}
caption{text-align:left;color:var(--muted);padding:4px 0}
td.bad{color:var(--bad);font-weight:600}
tr.total td{font-weight:600}
.two-col{display:flex;flex-wrap:wrap;gap:24px;align-items:flex-start}
.two-col>*{flex:1 1 380px}
.badge{display:inline-block;padding:0 7px;border-radius:9px;font-size:12px;background:#e7eaf0}
.badge.good{background:#dcf3e4;color:var(--good)}
.badge.bad{background:#fde4e1;color:var(--bad)}
.badge.warn{background:#fdf0d9;color:var(--warn)}
section.warnings{border-left:4px solid var(--warn)}
code{font:12px ui-monospace,"DejaVu Sans Mono",monospace;word-break:break-all}
footer{padding:8px 28px 24px;color:var(--muted);font-size:12px}
.view3d{display:flex;flex-wrap:wrap;gap:14px;align-items:flex-start}
.view3d-canvas{flex:1 1 560px;max-width:900px;position:relative}
#view3d{width:100%;height:480px;display:block;border:1px solid var(--line);border-radius:6px;background:#f4f6fa;touch-action:none}
#view3d-status{position:absolute;left:12px;top:10px}
.view3d-side{flex:0 1 260px}
.view3d-side fieldset{border:1px solid var(--line);border-radius:6px;margin:0 0 8px;padding:6px 10px}
.view3d-side label{display:block;cursor:pointer}
#view3d-legend .swatch{display:inline-block;width:14px;height:10px;border:1px solid #0003;vertical-align:middle}
tr[data-pick]{cursor:pointer}
tr.picked td{background:#fff3c4}
footer details pre{white-space:pre-wrap;font-size:11px}
h3{font-size:15px;margin:14px 0 6px}
@media print{.view3d{display:none}body{background:#fff}section{break-inside:avoid}}
)CSS";
}

const char* report_page_script() {
  return R"JS(
(function () {
  'use strict';
  var source = document.getElementById('report-data');
  var data = JSON.parse(source.textContent);
  // Keys are dot paths; a key segment may itself contain dots (stage names), so try longest first.
  function lookup(obj, parts) {
    if (parts.length === 0) return obj;
    if (obj === null || typeof obj !== 'object') return undefined;
    for (var k = parts.length; k >= 1; --k) {
      var key = parts.slice(0, k).join('.');
      if (Object.prototype.hasOwnProperty.call(obj, key)) {
        var v = lookup(obj[key], parts.slice(k));
        if (v !== undefined) return v;
      }
    }
    return undefined;
  }
  var nodes = document.querySelectorAll('[data-key][data-value]');
  var bad = [];
  for (var i = 0; i < nodes.length; ++i) {
    var key = nodes[i].getAttribute('data-key');
    var shown = nodes[i].getAttribute('data-value');
    var want = lookup(data, key.split('.'));
    var same = (want === null && shown === 'nan') || (typeof want === 'number' && Number(shown) === want);
    if (!same) bad.push(key);
  }
  if (bad.length > 0) {
    document.body.setAttribute('data-check', 'mismatch:' + bad.join(','));
    console.error('report.html: shown values differ from the embedded report.json: ' + bad.join(', '));
  } else {
    document.body.setAttribute('data-check', 'ok:' + nodes.length);
  }

  function sortable(table) {
    var heads = table.tHead.rows[0].cells;
    Array.prototype.forEach.call(heads, function (th, column) {
      th.addEventListener('click', function () {
        var numeric = th.getAttribute('data-type') === 'num';
        var ascending = th.getAttribute('aria-sort') !== 'ascending';
        Array.prototype.forEach.call(heads, function (h) { h.removeAttribute('aria-sort'); });
        th.setAttribute('aria-sort', ascending ? 'ascending' : 'descending');
        var body = table.tBodies[0];
        var rows = Array.prototype.slice.call(body.rows);
        function value(row) {
          var cell = row.cells[column];
          var s = cell.hasAttribute('data-sort') ? cell.getAttribute('data-sort') : cell.textContent;
          if (!numeric) return s;
          var x = parseFloat(s);
          return isNaN(x) ? Infinity : x;  // missing values last
        }
        rows.sort(function (a, b) {
          var x = value(a), y = value(b);
          var c = x < y ? -1 : (x > y ? 1 : 0);
          return ascending ? c : -c;
        });
        rows.forEach(function (r) { body.appendChild(r); });
      });
    });
  }
  Array.prototype.forEach.call(document.querySelectorAll('table.sortable'), sortable);
})();
)JS";
}

}  // namespace hexsweep
