#pragma once
// Debian's headless chromium as a test driver for report pages: loads a page
// from disk (software WebGL, no GPU), dumps the DOM after the scripts ran or
// takes a screenshot, and records the network log so tests can prove that the
// page requested nothing. The probe script below calls the page's
// window.hexsweepView hook (lib/report/viewer/viewer.js) and writes what it
// found as JSON into <pre id="probe">.
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "html_checks.h"

namespace hexsweep::test {

inline const char* chromium_binary() { return "/usr/bin/chromium"; }
inline bool have_chromium() { return std::filesystem::exists(chromium_binary()); }

struct ChromiumRun {
  int exit_code = -1;
  std::string dom;  // --dump-dom output (empty for a screenshot)
  std::string log;  // chromium's stderr
  std::string netlog_path;
};

// mode: "dom" (dump the DOM after the scripts ran) or "screenshot:<png path>".
inline ChromiumRun run_chromium(const std::filesystem::path& page, const std::filesystem::path& work,
                                const std::string& mode = "dom") {
  namespace fs = std::filesystem;
  const fs::path profile = work / "chromium-profile";
  fs::create_directories(profile);
  ChromiumRun r;
  const fs::path dom = work / "dom.html", log = work / "chromium.log", net = work / "netlog.json";
  fs::remove(net);
  r.netlog_path = net.string();
  std::ostringstream cmd;
  // Host names resolve to nothing, so no request can leave the machine whatever happens.
  cmd << "timeout 120 " << chromium_binary()
      << " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic --no-first-run"
         " --disable-background-networking --disable-component-update --disable-sync "
         "--no-default-browser-check"
         " '--host-resolver-rules=MAP * ~NOTFOUND' --window-size=1280,1400 --virtual-time-budget=8000"
         " --user-data-dir='"
      << profile.string() << "' --log-net-log='" << net.string() << "' --enable-logging=stderr --v=0 ";
  if (mode == "dom")
    cmd << "--dump-dom 'file://" << page.string() << "' > '" << dom.string() << "'";
  else
    cmd << "'--screenshot=" << mode.substr(mode.find(':') + 1) << "' 'file://" << page.string()
        << "' > /dev/null";
  cmd << " 2> '" << log.string() << "'";
  r.exit_code = std::system(cmd.str().c_str());
  if (mode == "dom") r.dom = read_text(dom.string());
  r.log = read_text(log.string());
  return r;
}

// Lines of chromium's log that come from the page: console output or script
// errors (SwiftShader's "GL Driver Message" performance notes are the
// browser's, not the page's).
inline std::string page_messages(const std::string& log) {
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line))
    if ((line.find("CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos ||
         line.find("SyntaxError") != std::string::npos) &&
        line.find("GL Driver Message") == std::string::npos)
      out += line + "\n";
  return out;
}

// URLs the page itself asked for (net log requests whose initiator is an
// origin; the browser's own background requests have none). Empty: no request.
inline std::string page_requests(const std::string& netlog_path) {
  const std::string text = read_text(netlog_path);
  if (text.empty()) return "<no net log>";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    return std::string("<net log unreadable: ") + e.what() + ">";
  }
  int start_job = -1;
  for (auto it = j["constants"]["logEventTypes"].begin(); it != j["constants"]["logEventTypes"].end(); ++it)
    if (it.key() == "URL_REQUEST_START_JOB") start_job = it.value().get<int>();
  std::string out;
  for (const auto& e : j["events"]) {
    if (e.value("type", -1) != start_job || !e.contains("params")) continue;
    const auto& p = e["params"];
    const std::string initiator = p.value("initiator", "not an origin");
    if (initiator != "not an origin") out += p.value("url", "?") + " (from " + initiator + ")\n";
  }
  return out;
}

// Calls the page's 3D view hook and writes the result into <pre id="probe">.
inline const char* probe_script() {
  return R"JS(<script>
(function () {
  var out = {view: document.body.getAttribute('data-view3d'), check: document.body.getAttribute('data-check')};
  var v = window.hexsweepView;
  if (v) {
    out.faces = v.faces;
    out.markers = v.markers;
    out.stats = v.canvasStats();
    var rc = document.getElementById('view3d').getBoundingClientRect();
    out.rect = [rc.left, rc.top, rc.right, rc.bottom];
    var ids = v.legend().ids || [];
    out.ids = ids;
    out.picks = [];
    ids.forEach(function (id) {
      var p = v.screenOf(id);
      if (p) { var r = v.clickAt(p[0], p[1]); out.picks.push([id, r.selected, r.row]); }
    });
    out.row_picks = ids.map(function (id) { return [id, v.clickRow(id)]; });
    v.select(null);
    v.showMarkers(false);
    if (document.querySelector('input[name="view3d-colour"][value="bound"]')) {
      v.colourMode('bound');
      out.bound = v.legend();
      out.bound_pixels = ids.map(function (id) { var p = v.screenOf(id); return [id, p ? v.pixelAt(p[0], p[1]) : null]; });
    }
    if (document.querySelector('input[name="view3d-colour"][value="value"]')) { v.colourMode('value'); out.value = v.legend(); }
    v.colourMode('block');
    v.showMarkers(true);
  }
  out.resources = performance.getEntriesByType('resource').length;
  var pre = document.createElement('pre');
  pre.id = 'probe';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>)JS";
}

// A copy of the page with the probe inserted before </body>.
inline std::filesystem::path with_probe(const std::filesystem::path& page,
                                        const std::filesystem::path& work) {
  std::string html = read_text(page.string());
  const size_t at = html.rfind("</body>");
  html.insert(at == std::string::npos ? html.size() : at, probe_script());
  const std::filesystem::path out = work / (page.stem().string() + ".probe.html");
  std::ofstream(out.string()) << html;
  return out;
}

// The probe's JSON from a dumped DOM (null JSON when missing).
inline nlohmann::json probe_result(const std::string& dom) {
  const size_t at = dom.find("<pre id=\"probe\">");
  if (at == std::string::npos) return nullptr;
  const size_t open = at + 16, close = dom.find("</pre>", open);
  std::string s = dom.substr(open, close - open);
  // Undo the DOM serializer's text escaping.
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}}) {
    for (size_t k = s.find(from); k != std::string::npos; k = s.find(from, k + 1))
      s.replace(k, from.size(), to);
  }
  try {
    return nlohmann::json::parse(s);
  } catch (const std::exception&) {
    return nullptr;
  }
}

// Fraction of pixels in the rectangle [x0,x1) x [y0,y1) of an RGB(A) PNG that
// differ from `background` by more than 12 (sum of channel differences), and
// the number of distinct colours there (5 bits per channel); "error ..." if
// the PNG cannot be decoded. Decoded by python3's zlib (no imaging library).
inline std::string png_region_stats(const std::string& png, int x0, int y0, int x1, int y1,
                                    const std::array<int, 3>& background) {
  const std::string script = R"PY(
import sys, zlib, struct
path, x0, y0, x1, y1, br, bg, bb = sys.argv[1], *map(int, sys.argv[2:])
data = open(path, 'rb').read()
if data[:8] != b'\x89PNG\r\n\x1a\n': print('error not a png'); sys.exit()
pos, idat, w = 8, b'', 0
while pos < len(data):
    n, = struct.unpack('>I', data[pos:pos+4]); kind = data[pos+4:pos+8]; body = data[pos+8:pos+8+n]; pos += 12 + n
    if kind == b'IHDR':
        w, h, depth, ctype, _, _, inter = struct.unpack('>IIBBBBB', body)
        if depth != 8 or ctype not in (2, 6) or inter: print('error unsupported png'); sys.exit()
        bpp = 3 if ctype == 2 else 4
    elif kind == b'IDAT': idat += body
raw = zlib.decompress(idat); stride = w * bpp; rows = []; prev = bytearray(stride); i = 0
for y in range(h):
    f = raw[i]; line = bytearray(raw[i+1:i+1+stride]); i += 1 + stride
    for x in range(stride):
        a = line[x-bpp] if x >= bpp else 0; b = prev[x]; c = prev[x-bpp] if x >= bpp else 0
        if f == 1: line[x] = (line[x] + a) & 255
        elif f == 2: line[x] = (line[x] + b) & 255
        elif f == 3: line[x] = (line[x] + ((a + b) >> 1)) & 255
        elif f == 4:
            p = a + b - c; pa, pb, pc = abs(p-a), abs(p-b), abs(p-c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    rows.append(line); prev = line
other, total, colours = 0, 0, set()
for y in range(max(0, y0), min(h, y1)):
    r = rows[y]
    for x in range(max(0, x0), min(w, x1)):
        R, G, B = r[bpp*x], r[bpp*x+1], r[bpp*x+2]
        total += 1; other += abs(R-br) + abs(G-bg) + abs(B-bb) > 12; colours.add((R >> 3, G >> 3, B >> 3))
print('ok %.4f %d %d' % (other / max(total, 1), len(colours), total))
)PY";
  const std::string file = png + ".stats.py";
  std::ofstream(file) << script;
  std::ostringstream cmd;
  cmd << python3() << " " << file << " '" << png << "' " << x0 << " " << y0 << " " << x1 << " " << y1 << " "
      << background[0] << " " << background[1] << " " << background[2] << " 2>&1";
  return run_capture(cmd.str());
}

}  // namespace hexsweep::test
