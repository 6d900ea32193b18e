#include "report/run_report.h"

#include <algorithm>

#include <sys/resource.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "mesh/error.h"

namespace hexsweep {
namespace {

using json = nlohmann::json;

// nlohmann writes NaN/inf as null anyway; being explicit keeps the intent visible.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

template <class T>
json optional_number(const std::optional<T>& v) {
  return v ? number(double(*v)) : json(nullptr);
}

json histogram_json(const ReportHistogram& h) { return {{"edges", h.edges}, {"counts", h.counts}}; }

// Reading: every accessor names the full key path in its error.
struct Reader {
  std::string source;

  static std::string join(const std::string& path, const char* key) {
    return path.empty() ? std::string(key) : path + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(source, "key '" + key + "' " + problem);
  }
  const json& need(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) fail(path, "is not an object");
    auto it = obj.find(key);
    if (it == obj.end()) fail(join(path, key), "is missing");
    return *it;
  }
  // nullptr when absent or null.
  const json* maybe(const json& obj, const char* key) const {
    if (!obj.is_object()) return nullptr;
    auto it = obj.find(key);
    if (it == obj.end() || it->is_null()) return nullptr;
    return &*it;
  }
  double real(const json& j, const std::string& path) const {
    if (j.is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!j.is_number()) fail(path, "must be a number or null");
    return j.get<double>();
  }
  double real(const json& obj, const std::string& path, const char* key) const {
    return real(need(obj, path, key), join(path, key));
  }
  long long integer(const json& obj, const std::string& path, const char* key) const {
    const json& j = need(obj, path, key);
    if (!j.is_number_integer()) fail(join(path, key), "must be an integer");
    return j.get<long long>();
  }
  std::string text(const json& obj, const std::string& path, const char* key) const {
    const json& j = need(obj, path, key);
    if (!j.is_string()) fail(join(path, key), "must be a string");
    return j.get<std::string>();
  }
  bool boolean(const json& obj, const std::string& path, const char* key) const {
    const json& j = need(obj, path, key);
    if (!j.is_boolean()) fail(join(path, key), "must be true or false");
    return j.get<bool>();
  }
  std::optional<double> opt_real(const json& obj, const std::string& path, const char* key) const {
    const json* j = maybe(obj, key);
    if (!j) return std::nullopt;
    return real(*j, join(path, key));
  }
  const json& array(const json& obj, const std::string& path, const char* key) const {
    const json& j = need(obj, path, key);
    if (!j.is_array()) fail(join(path, key), "must be an array");
    return j;
  }
  std::vector<std::string> strings(const json& obj, const std::string& path, const char* key) const {
    std::vector<std::string> out;
    const json* j = maybe(obj, key);
    if (!j) return out;
    if (!j->is_array()) fail(join(path, key), "must be an array of strings");
    for (const json& s : *j) {
      if (!s.is_string()) fail(join(path, key), "must be an array of strings");
      out.push_back(s.get<std::string>());
    }
    return out;
  }
  ReportHistogram histogram(const json& j, const std::string& path) const {
    ReportHistogram h;
    for (const json& e : array(j, path, "edges")) h.edges.push_back(real(e, path + ".edges"));
    for (const json& c : array(j, path, "counts")) {
      if (!c.is_number_integer() || c.get<long long>() < 0)
        fail(path + ".counts", "must hold non-negative integers");
      h.counts.push_back(c.get<long long>());
    }
    if (h.edges.size() != h.counts.size() + 1 && !(h.edges.empty() && h.counts.empty()))
      fail(path, "must have one more edge than counts");
    for (size_t i = 1; i < h.edges.size(); ++i)
      if (!(h.edges[i] > h.edges[i - 1])) fail(path + ".edges", "must increase strictly");
    return h;
  }
};

}  // namespace

int certified_patch_count(const PatchesReport& patches) {
  int n = 0;
  for (const PatchEntry& p : patches.per_patch) n += p.status == "certified";
  return n;
}

nlohmann::json to_json(const RunReport& r) {
  json j;
  j["schema"] = "hexsweep-report";
  j["schema_version"] = report_schema_version;
  j["tool"] = {{"name", "hexsweep"}, {"version", r.tool_version}};
  j["command"] = r.command;
  if (r.command == "check") j["checked"] = {{"file", r.checked_file}, {"format", r.checked_format}};
  j["command_line"] = r.command_line;
  j["resolution"] = r.resolution ? json(*r.resolution) : json(nullptr);
  j["degree"] = r.degree ? json(*r.degree) : json(nullptr);

  if (r.input) {
    j["input"] = {{"file", r.input->file},
                  {"vertices", r.input->vertices},
                  {"faces", r.input->faces},
                  {"genus", r.input->genus},
                  {"bbox_diagonal", number(r.input->bbox_diagonal)},
                  {"repairs", nullptr}};
    if (const auto& rep = r.input->repairs) {
      json counts = json::object();
      for (const auto& [kind, n] : rep->counts) counts[kind] = n;
      counts["self_intersections_removed"] = rep->self_intersections_removed;
      counts["total"] = rep->total;
      j["input"]["repairs"] = counts;
    }
  } else {
    j["input"] = nullptr;
  }

  if (r.tet)
    j["tet"] = {{"vertices", r.tet->vertices},
                {"tets", r.tet->tets},
                {"mesher", r.tet->mesher.empty() ? json(nullptr) : json(r.tet->mesher)},
                {"notes", r.tet->notes}};
  else
    j["tet"] = nullptr;

  if (r.slices) {
    json saddles = json::array();
    for (const SaddleReport& s : r.slices->saddles) {
      json o = {{"u", number(s.u)},
                {"position", {number(s.position[0]), number(s.position[1]), number(s.position[2])}}};
      if (!s.kind.empty()) o["kind"] = s.kind, o["on_surface"] = s.on_surface;
      saddles.push_back(o);
    }
    j["slices"] = {{"count", r.slices->count}, {"saddles", saddles}};
  } else {
    j["slices"] = nullptr;
  }

  if (r.hex) {
    const ScaledJacobianReport& sj = r.hex->scaled_jacobian;
    j["hex"] = {{"elements", r.hex->elements},
                {"scaled_jacobian",
                 {{"min", number(sj.min)}, {"mean", number(sj.mean)}, {"histogram", histogram_json(sj.histogram)}}},
                {"inverted", r.hex->inverted},
                {"inverted_ids", r.hex->inverted_ids}};
    if (r.hex->folded_inside) {
      j["hex"]["folded_inside"] = *r.hex->folded_inside;
      j["hex"]["folded_inside_ids"] = r.hex->folded_inside_ids;
    }
    if (r.hex->volume_error || r.hex->input_to_hex || r.hex->hex_to_input)
      j["hex"]["fidelity"] = {{"volume_error", optional_number(r.hex->volume_error)},
                              {"input_to_hex", optional_number(r.hex->input_to_hex)},
                              {"hex_to_input", optional_number(r.hex->hex_to_input)}};
    if (!r.hex->ends.empty()) {
      json ends = json::array();
      for (const HexReport::End& e : r.hex->ends)
        ends.push_back({{"end", e.end}, {"style", e.style}, {"rim_angle_deg", number(e.rim_angle_deg)},
                        {"reason", e.reason}});
      j["hex"]["ends"] = ends;
    }
    if (const auto& f = r.hex->features)
      j["hex"]["features"] = {{"chains", f->chains},   {"chains_snapped", f->chains_snapped},
                              {"chains_short", f->chains_short}, {"corners", f->corners},
                              {"corners_snapped", f->corners_snapped}};
    if (const auto& sh = r.hex->shape)
      j["hex"]["shape"] = {{"aspect_ratio_mean", number(sh->aspect_ratio_mean)},
                           {"aspect_ratio_max", number(sh->aspect_ratio_max)},
                           {"edge_ratio_max", number(sh->edge_ratio_max)},
                           {"sweep_shear_mean_deg", number(sh->sweep_shear_mean_deg)},
                           {"sweep_shear_max_deg", number(sh->sweep_shear_max_deg)}};
    if (r.hex->optimizer_rounds > 0) j["hex"]["optimizer_rounds"] = r.hex->optimizer_rounds;
    if (const auto& u = r.hex->untangle)
      j["hex"]["untangle"] = {{"inverted_before", u->inverted_before},
                              {"inverted_after", u->inverted_after},
                              {"steps", u->steps},
                              {"vertices", u->vertices},
                              {"region_vertices", u->region_vertices},
                              {"seconds", number(u->seconds)}};
    if (const auto& b = r.hex->branching) {
      json branches = json::array(), events = json::array();
      for (const auto& x : b->branches) {
        json o = {{"levels", {x.first_level, x.last_level}},
                  {"slices", x.slices},
                  {"layers", x.layers},
                  {"resolution", x.resolution},
                  {"start", x.start},
                  {"end", x.end}};
        if (x.u[0] >= 0) o["u"] = {number(x.u[0]), number(x.u[1])};
        branches.push_back(o);
      }
      for (const auto& e : b->events)
        events.push_back({{"kind", e.kind}, {"u", number(e.value)}, {"below", e.below}, {"above", e.above},
                          {"hexes", e.hexes}, {"crotch_hexes", e.crotch_hexes}, {"bridge_hexes", e.bridge_hexes}});
      j["hex"]["branching"] = {{"bifurcation", b->bifurcation}, {"branches", branches}, {"events", events}};
      if (!b->closures.empty()) {
        json closures = json::array();
        for (const auto& c : b->closures)
          closures.push_back({{"cut", c.cut}, {"from", c.from}, {"to", c.to}, {"rotation", c.rotation}});
        j["hex"]["branching"]["closures"] = closures;
      }
    }
  } else {
    j["hex"] = nullptr;
  }

  if (r.base_complex)
    j["base_complex"] = {{"components", r.base_complex->components},
                         {"singular_edges", r.base_complex->singular_edges},
                         {"singular_curves", r.base_complex->singular_curves},
                         {"singular_nodes", r.base_complex->singular_nodes}};
  if (r.base_complex && !r.base_complex->blocks.empty()) {
    json blocks = json::array();
    for (const BlockEntry& b : r.base_complex->blocks)
      blocks.push_back({{"id", b.id}, {"size", b.size}, {"hexes", b.hexes}, {"scaled_min", number(b.scaled_min)},
                        {"scaled_mean", number(b.scaled_mean)}, {"inverted", b.inverted}});
    j["base_complex"]["blocks"] = blocks;
  }
  if (!r.base_complex)
    j["base_complex"] = nullptr;

  if (r.patches) {
    const PatchesReport& p = *r.patches;
    json per = json::array();
    for (const PatchEntry& e : p.per_patch)
      per.push_back({{"id", e.id},
                     {"status", e.status},
                     {"min_det_bound", number(e.min_det_bound)},
                     {"scaled_min", number(e.scaled_min)},
                     {"scaled_mean", number(e.scaled_mean)},
                     {"deviation_max_rel", optional_number(e.deviation_max_rel)},
                     {"deviation_rms_rel", optional_number(e.deviation_rms_rel)},
                     {"remedy", e.remedy},
                     {"degree", {e.degree[0], e.degree[1], e.degree[2]}},
                     {"worst_point", e.worst_point ? json{{"what", e.worst_point->what},
                                                          {"parameter", {number(e.worst_point->parameter[0]),
                                                                         number(e.worst_point->parameter[1]),
                                                                         number(e.worst_point->parameter[2])}},
                                                          {"position", {number(e.worst_point->position[0]),
                                                                        number(e.worst_point->position[1]),
                                                                        number(e.worst_point->position[2])}},
                                                          {"value", number(e.worst_point->value)}}
                                                   : json(nullptr)}});
    j["patches"] = {
        {"count", p.count},
        {"degree", p.degree},
        {"certified", certified_patch_count(p)},
        {"jacobian",
         {{"certified_positive", p.jacobian.certified_positive},
          {"min_det_bound", number(p.jacobian.min_det_bound)},
          {"scaled_min", number(p.jacobian.scaled_min)},
          {"scaled_mean", number(p.jacobian.scaled_mean)}}},
        {"interface_gap_max", optional_number(p.interface_gap_max)},
        {"surface_deviation",
         p.surface_deviation
             ? json{{"max_rel", number(p.surface_deviation->max_rel)}, {"rms_rel", number(p.surface_deviation->rms_rel)}}
             : json(nullptr)},
        {"scaled_jacobian_histogram",
         p.scaled_jacobian_histogram ? histogram_json(*p.scaled_jacobian_histogram) : json(nullptr)},
        {"per_patch", per}};
    if (!p.interfaces.empty()) {
      json faces = json::array();
      for (const InterfaceEntry& f : p.interfaces)
        faces.push_back({{"patch_a", f.patch_a}, {"side_a", f.side_a}, {"patch_b", f.patch_b}, {"side_b", f.side_b},
                         {"gap", number(f.gap)}});
      j["patches"]["interfaces"] = faces;
    }
  } else {
    j["patches"] = nullptr;
  }

  // JSON objects are unordered (and nlohmann sorts keys), so the stage order is kept in "stages".
  json timings = json::object();
  json stages = json::array();
  for (const auto& [name, seconds] : r.timings_s) {
    timings[name] = number(seconds);
    stages.push_back(name);
  }
  timings["total"] = optional_number(r.total_s);
  j["timings_s"] = timings;
  j["stages"] = stages;
  j["peak_memory_mb"] = optional_number(r.peak_memory_mb);
  json resources = json::array();
  for (const StageResources& s : r.stage_resources)
    resources.push_back({{"stage", s.stage},
                         {"wall_s", number(s.wall_s)},
                         {"cpu_s", optional_number(s.cpu_s)},
                         {"peak_memory_mb", optional_number(s.peak_memory_mb)}});
  j["stage_resources"] = resources;
  if (r.automatic_search) {
    const SearchReport& a = *r.automatic_search;
    json list = json::array();
    auto opt_int = [](const std::optional<long long>& x) { return x ? json(*x) : json(nullptr); };
    for (const SearchReport::Candidate& c : a.candidates)
      list.push_back({{"label", c.label},
                      {"status", c.status},
                      {"error", c.error.empty() ? json(nullptr) : json(c.error)},
                      {"inverted", opt_int(c.inverted)},
                      {"folded_inside", opt_int(c.folded_inside)},
                      {"blocks", opt_int(c.blocks)},
                      {"min_sj", optional_number(c.min_sj)},
                      {"mean_sj", optional_number(c.mean_sj)},
                      {"volume_error", optional_number(c.volume_error)},
                      {"input_to_hex", optional_number(c.input_to_hex)},
                      {"seconds", optional_number(c.seconds)},
                      {"untangled", c.untangled ? json(*c.untangled) : json(nullptr)}});
    j["automatic_search"] = {{"candidates", list},
                             {"winner", a.winner},
                             {"reason", a.reason},
                             {"screened", a.screened},
                             {"width", opt_int(a.width)},
                             {"extremities", a.extremities.empty() ? json(nullptr) : json(a.extremities)}};
  } else {
    j["automatic_search"] = nullptr;
  }
  if (r.time_limit)
    j["time_limit"] = {{"seconds", number(r.time_limit->seconds)},
                       {"reached", r.time_limit->reached},
                       {"stopped", r.time_limit->stopped}};
  else
    j["time_limit"] = nullptr;
  j["warnings"] = r.warnings;
  j["output_files"] = r.output_files;
  if (r.error)
    j["error"] = {{"code", r.error->code}, {"name", r.error->name}, {"message", r.error->message},
                  {"stage", r.error->stage}};
  else
    j["error"] = nullptr;
  return j;
}

RunReport report_from_json(const nlohmann::json& j, const std::string& source) {
  Reader rd{source};
  if (!j.is_object()) throw InputError(source, "is not a JSON object");
  if (const json* s = rd.maybe(j, "schema"); s && *s != "hexsweep-report")
    rd.fail("schema", "is not \"hexsweep-report\"");
  if (const json* v = rd.maybe(j, "schema_version");
      v && (!v->is_number_integer() || v->get<int>() > report_schema_version))
    rd.fail("schema_version", "is newer than this reader (" + std::to_string(report_schema_version) + ")");

  RunReport r;
  if (const json* t = rd.maybe(j, "tool")) r.tool_version = rd.text(*t, "tool", "version");
  if (rd.maybe(j, "command")) r.command = rd.text(j, "", "command");
  if (const json* c = rd.maybe(j, "checked")) {
    r.checked_file = rd.text(*c, "checked", "file");
    r.checked_format = rd.text(*c, "checked", "format");
  }
  r.command_line = rd.strings(j, "", "command_line");
  if (const json* res = rd.maybe(j, "resolution")) {
    if (!res->is_array() || res->size() != 3) rd.fail("resolution", "must be [U, V, W] or null");
    std::array<int, 3> a{};
    for (int i = 0; i < 3; ++i) {
      if (!(*res)[i].is_number_integer()) rd.fail("resolution", "must hold integers");
      a[i] = (*res)[i].get<int>();
    }
    r.resolution = a;
  }
  if (const json* d = rd.maybe(j, "degree")) {
    if (!d->is_number_integer()) rd.fail("degree", "must be an integer or null");
    r.degree = d->get<int>();
  }

  if (const json* in = rd.maybe(j, "input")) {
    InputReport x;
    x.file = rd.text(*in, "input", "file");
    x.vertices = rd.integer(*in, "input", "vertices");
    x.faces = rd.integer(*in, "input", "faces");
    x.genus = int(rd.integer(*in, "input", "genus"));
    x.bbox_diagonal = rd.real(*in, "input", "bbox_diagonal");
    if (const json* rep = rd.maybe(*in, "repairs")) {
      if (!rep->is_object()) rd.fail("input.repairs", "must be an object or null");
      InputReport::Repairs x_r;
      x_r.self_intersections_removed = rd.boolean(*rep, "input.repairs", "self_intersections_removed");
      x_r.total = rd.integer(*rep, "input.repairs", "total");
      for (const auto& [kind, n] : rep->items()) {
        if (kind == "self_intersections_removed" || kind == "total") continue;
        if (!n.is_number_integer() || n.get<long long>() < 0) rd.fail("input.repairs." + kind, "must be a non-negative integer");
        x_r.counts.push_back({kind, n.get<long long>()});
      }
      x.repairs = x_r;
    }
    r.input = x;
  }
  if (const json* t = rd.maybe(j, "tet")) {
    TetReport x{rd.integer(*t, "tet", "vertices"), rd.integer(*t, "tet", "tets"), {}, {}};
    if (const json* m = rd.maybe(*t, "mesher")) {  // absent in reports written before it existed
      if (!m->is_string()) rd.fail("tet.mesher", "must be a string or null");
      x.mesher = m->get<std::string>();
    }
    x.notes = rd.strings(*t, "tet", "notes");
    r.tet = x;
  }
  if (const json* e = rd.maybe(j, "error")) {
    ReportError x;
    x.code = int(rd.integer(*e, "error", "code"));
    x.name = rd.text(*e, "error", "name");
    x.message = rd.text(*e, "error", "message");
    x.stage = rd.text(*e, "error", "stage");
    r.error = x;
  }
  if (const json* s = rd.maybe(j, "slices")) {
    SlicesReport x;
    x.count = int(rd.integer(*s, "slices", "count"));
    for (const json& sd : rd.array(*s, "slices", "saddles")) {
      SaddleReport q;
      q.u = rd.real(sd, "slices.saddles[]", "u");
      const json& p = rd.need(sd, "slices.saddles[]", "position");
      if (!p.is_array() || p.size() != 3) rd.fail("slices.saddles[].position", "must be [x, y, z]");
      for (int i = 0; i < 3; ++i) q.position[size_t(i)] = rd.real(p[size_t(i)], "slices.saddles[].position");
      if (const json* k = rd.maybe(sd, "kind")) {
        if (!k->is_string()) rd.fail("slices.saddles[].kind", "must be a string");
        q.kind = k->get<std::string>();
      }
      if (const json* o = rd.maybe(sd, "on_surface")) {
        if (!o->is_boolean()) rd.fail("slices.saddles[].on_surface", "must be true or false");
        q.on_surface = o->get<bool>();
      }
      x.saddles.push_back(q);
    }
    r.slices = x;
  }
  if (const json* h = rd.maybe(j, "hex")) {
    HexReport x;
    x.elements = rd.integer(*h, "hex", "elements");
    const json& sj = rd.need(*h, "hex", "scaled_jacobian");
    x.scaled_jacobian.min = rd.real(sj, "hex.scaled_jacobian", "min");
    x.scaled_jacobian.mean = rd.real(sj, "hex.scaled_jacobian", "mean");
    x.scaled_jacobian.histogram =
        rd.histogram(rd.need(sj, "hex.scaled_jacobian", "histogram"), "hex.scaled_jacobian.histogram");
    x.inverted = rd.integer(*h, "hex", "inverted");
    // An optional array of hex ids hex.<key>.
    auto ids = [&](const char* key, std::vector<long long>& out) {
      const json* a = rd.maybe(*h, key);
      if (!a) return;
      const std::string where = std::string("hex.") + key;
      if (!a->is_array()) rd.fail(where, "must be an array");
      for (const json& id : *a) {
        if (!id.is_number_integer()) rd.fail(where, "must hold integers");
        out.push_back(id.get<long long>());
      }
    };
    ids("inverted_ids", x.inverted_ids);
    if (rd.maybe(*h, "folded_inside")) x.folded_inside = rd.integer(*h, "hex", "folded_inside");
    ids("folded_inside_ids", x.folded_inside_ids);
    if (const json* f = rd.maybe(*h, "fidelity")) {
      x.volume_error = rd.opt_real(*f, "hex.fidelity", "volume_error");
      x.input_to_hex = rd.opt_real(*f, "hex.fidelity", "input_to_hex");
      x.hex_to_input = rd.opt_real(*f, "hex.fidelity", "hex_to_input");
    }
    if (const json* f = rd.maybe(*h, "features")) {
      HexReport::Features x_f;
      x_f.chains = int(rd.integer(*f, "hex.features", "chains"));
      x_f.chains_snapped = int(rd.integer(*f, "hex.features", "chains_snapped"));
      x_f.chains_short = int(rd.integer(*f, "hex.features", "chains_short"));
      x_f.corners = int(rd.integer(*f, "hex.features", "corners"));
      x_f.corners_snapped = int(rd.integer(*f, "hex.features", "corners_snapped"));
      x.features = x_f;
    }
    if (const json* sh = rd.maybe(*h, "shape")) {
      HexReport::Shape x_s;
      x_s.aspect_ratio_mean = rd.real(*sh, "hex.shape", "aspect_ratio_mean");
      x_s.aspect_ratio_max = rd.real(*sh, "hex.shape", "aspect_ratio_max");
      if (sh->contains("edge_ratio_max")) x_s.edge_ratio_max = rd.real(*sh, "hex.shape", "edge_ratio_max");
      x_s.sweep_shear_mean_deg = rd.real(*sh, "hex.shape", "sweep_shear_mean_deg");
      x_s.sweep_shear_max_deg = rd.real(*sh, "hex.shape", "sweep_shear_max_deg");
      x.shape = x_s;
    }
    if (rd.maybe(*h, "optimizer_rounds")) x.optimizer_rounds = int(rd.integer(*h, "hex", "optimizer_rounds"));
    if (const json* u = rd.maybe(*h, "untangle")) {
      HexReport::Untangle x_u;
      x_u.inverted_before = int(rd.integer(*u, "hex.untangle", "inverted_before"));
      x_u.inverted_after = int(rd.integer(*u, "hex.untangle", "inverted_after"));
      x_u.steps = int(rd.integer(*u, "hex.untangle", "steps"));
      x_u.vertices = int(rd.integer(*u, "hex.untangle", "vertices"));
      // Reports before 2026-12-24 have neither.
      if (const json* rv = rd.maybe(*u, "region_vertices")) {
        if (!rv->is_array()) rd.fail("hex.untangle.region_vertices", "must be an array");
        for (const json& n : *rv) {
          if (!n.is_number_integer()) rd.fail("hex.untangle.region_vertices", "must hold integers");
          x_u.region_vertices.push_back(n.get<int>());
        }
      }
      if (rd.maybe(*u, "seconds")) x_u.seconds = rd.real(*u, "hex.untangle", "seconds");
      x.untangle = x_u;
    }
    if (const json* br = rd.maybe(*h, "branching")) {
      HexReport::Branching xb;
      const json& bs = rd.need(*br, "hex.branching", "branches");
      const json& es = rd.need(*br, "hex.branching", "events");
      if (!bs.is_array() || !es.is_array()) rd.fail("hex.branching", "branches and events must be arrays");
      if (const json* st = rd.maybe(*br, "bifurcation")) {
        if (!st->is_string()) rd.fail("hex.branching.bifurcation", "must be a string");
        xb.bifurcation = st->get<std::string>();
      }
      auto ints = [&](const json& a, const std::string& path) {
        std::vector<int> v;
        if (!a.is_array()) rd.fail(path, "must be an array of integers");
        for (const json& k : a) {
          if (!k.is_number_integer()) rd.fail(path, "must be an array of integers");
          v.push_back(k.get<int>());
        }
        return v;
      };
      auto text = [&](const json& o, const std::string& path, const char* key) {
        const json& t = rd.need(o, path, key);
        if (!t.is_string()) rd.fail(path + "." + key, "must be a string");
        return t.get<std::string>();
      };
      for (const json& e : bs) {
        const std::string path = "hex.branching.branches[]";
        HexReport::Branching::Branch x_b;
        const std::vector<int> lv = ints(rd.need(e, path, "levels"), path + ".levels");
        const std::vector<int> res = ints(rd.need(e, path, "resolution"), path + ".resolution");
        if (lv.size() != 2 || res.size() != 3) rd.fail(path, "levels must be [first, last], resolution [u, v, ring]");
        x_b.first_level = lv[0];
        x_b.last_level = lv[1];
        x_b.resolution = {res[0], res[1], res[2]};
        x_b.slices = int(rd.integer(e, path, "slices"));
        x_b.layers = int(rd.integer(e, path, "layers"));
        x_b.start = text(e, path, "start");
        x_b.end = text(e, path, "end");
        if (const json* uu = rd.maybe(e, "u")) {
          if (!uu->is_array() || uu->size() != 2) rd.fail(path + ".u", "must be [first, last]");
          for (int i = 0; i < 2; ++i) x_b.u[size_t(i)] = rd.real((*uu)[size_t(i)], path + ".u");
        }
        xb.branches.push_back(x_b);
      }
      for (const json& e : es) {
        const std::string path = "hex.branching.events[]";
        HexReport::Branching::Event x_e;
        x_e.kind = text(e, path, "kind");
        x_e.value = rd.real(e, path, "u");
        x_e.below = ints(rd.need(e, path, "below"), path + ".below");
        x_e.above = ints(rd.need(e, path, "above"), path + ".above");
        x_e.hexes = int(rd.integer(e, path, "hexes"));
        x_e.crotch_hexes = int(rd.integer(e, path, "crotch_hexes"));
        if (e.contains("bridge_hexes")) x_e.bridge_hexes = int(rd.integer(e, path, "bridge_hexes"));
        xb.events.push_back(x_e);
      }
      if (const json* cs = rd.maybe(*br, "closures")) {
        if (!cs->is_array()) rd.fail("hex.branching.closures", "must be an array");
        for (const json& c : *cs) {
          const std::string path = "hex.branching.closures[]";
          HexReport::Branching::Closure x_c;
          x_c.cut = text(c, path, "cut");
          x_c.from = int(rd.integer(c, path, "from"));
          x_c.to = int(rd.integer(c, path, "to"));
          x_c.rotation = int(rd.integer(c, path, "rotation"));
          xb.closures.push_back(x_c);
        }
      }
      x.branching = xb;
    }
    if (const json* ends = rd.maybe(*h, "ends")) {
      if (!ends->is_array()) rd.fail("hex.ends", "must be an array");
      for (const json& e : *ends) {
        HexReport::End x_end;
        const json& end = rd.need(e, "hex.ends[]", "end");
        const json& style = rd.need(e, "hex.ends[]", "style");
        if (!end.is_string() || !style.is_string()) rd.fail("hex.ends[]", "end and style must be strings");
        x_end.end = end.get<std::string>();
        x_end.style = style.get<std::string>();
        x_end.rim_angle_deg = rd.real(e, "hex.ends[]", "rim_angle_deg");
        if (const json* why = rd.maybe(e, "reason")) {
          if (!why->is_string()) rd.fail("hex.ends[].reason", "must be a string");
          x_end.reason = why->get<std::string>();
        }
        x.ends.push_back(x_end);
      }
    }
    r.hex = x;
  }
  if (const json* b = rd.maybe(j, "base_complex")) {
    BaseComplexReport x;
    x.components = int(rd.integer(*b, "base_complex", "components"));
    x.singular_edges = int(rd.integer(*b, "base_complex", "singular_edges"));
    x.singular_curves = int(rd.integer(*b, "base_complex", "singular_curves"));
    x.singular_nodes = int(rd.integer(*b, "base_complex", "singular_nodes"));
    if (const json* bl = rd.maybe(*b, "blocks")) {
      if (!bl->is_array()) rd.fail("base_complex.blocks", "must be an array");
      for (const json& e : *bl) {
        const std::string path = "base_complex.blocks[]";
        BlockEntry q;
        q.id = int(rd.integer(e, path, "id"));
        const json& sz = rd.need(e, path, "size");
        if (!sz.is_array() || sz.size() != 3) rd.fail(path + ".size", "must be [a, b, c]");
        for (int k = 0; k < 3; ++k) {
          if (!sz[size_t(k)].is_number_integer()) rd.fail(path + ".size", "must hold integers");
          q.size[size_t(k)] = sz[size_t(k)].get<int>();
        }
        q.hexes = rd.integer(e, path, "hexes");
        q.scaled_min = rd.real(e, path, "scaled_min");
        q.scaled_mean = rd.real(e, path, "scaled_mean");
        q.inverted = rd.integer(e, path, "inverted");
        x.blocks.push_back(q);
      }
    }
    r.base_complex = x;
  }
  if (const json* p = rd.maybe(j, "patches")) {
    PatchesReport x;
    x.count = int(rd.integer(*p, "patches", "count"));
    x.degree = int(rd.integer(*p, "patches", "degree"));
    const json& jac = rd.need(*p, "patches", "jacobian");
    x.jacobian.certified_positive = rd.boolean(jac, "patches.jacobian", "certified_positive");
    x.jacobian.min_det_bound = rd.real(jac, "patches.jacobian", "min_det_bound");
    x.jacobian.scaled_min = rd.real(jac, "patches.jacobian", "scaled_min");
    x.jacobian.scaled_mean = rd.real(jac, "patches.jacobian", "scaled_mean");
    x.interface_gap_max = rd.opt_real(*p, "patches", "interface_gap_max");
    if (const json* d = rd.maybe(*p, "surface_deviation"))
      x.surface_deviation = SurfaceDeviationReport{rd.real(*d, "patches.surface_deviation", "max_rel"),
                                                   rd.real(*d, "patches.surface_deviation", "rms_rel")};
    if (const json* hh = rd.maybe(*p, "scaled_jacobian_histogram"))
      x.scaled_jacobian_histogram = rd.histogram(*hh, "patches.scaled_jacobian_histogram");
    for (const json& e : rd.array(*p, "patches", "per_patch")) {
      const std::string path = "patches.per_patch[]";
      PatchEntry q;
      q.id = int(rd.integer(e, path, "id"));
      q.status = rd.text(e, path, "status");
      q.min_det_bound = rd.real(e, path, "min_det_bound");
      q.scaled_min = rd.real(e, path, "scaled_min");
      q.scaled_mean = rd.real(e, path, "scaled_mean");
      q.deviation_max_rel = rd.opt_real(e, path, "deviation_max_rel");
      q.deviation_rms_rel = rd.opt_real(e, path, "deviation_rms_rel");
      q.remedy = rd.text(e, path, "remedy");
      if (const json* d = rd.maybe(e, "degree")) {  // absent in reports written before it existed
        if (!d->is_array() || d->size() != 3) rd.fail(path + ".degree", "must be [p_u, p_v, p_w]");
        for (int k = 0; k < 3; ++k) {
          const json& v = (*d)[size_t(k)];
          if (!v.is_number_integer()) rd.fail(path + ".degree", "must be [p_u, p_v, p_w] integers");
          q.degree[size_t(k)] = v.get<int>();
        }
      }
      if (const json* w = rd.maybe(e, "worst_point")) {
        WorstPoint wp;
        wp.what = rd.text(*w, path + ".worst_point", "what");
        for (const char* key : {"parameter", "position"}) {
          const json& a = rd.need(*w, path + ".worst_point", key);
          if (!a.is_array() || a.size() != 3) rd.fail(path + ".worst_point." + key, "must be [x, y, z]");
          auto& dst = std::string(key) == "parameter" ? wp.parameter : wp.position;
          for (int k = 0; k < 3; ++k) dst[size_t(k)] = rd.real(a[size_t(k)], path + ".worst_point." + key);
        }
        wp.value = rd.real(*w, path + ".worst_point", "value");
        q.worst_point = wp;
      }
      x.per_patch.push_back(q);
    }
    if (const json* fs = rd.maybe(*p, "interfaces")) {
      if (!fs->is_array()) rd.fail("patches.interfaces", "must be an array");
      for (const json& e : *fs) {
        const std::string path = "patches.interfaces[]";
        InterfaceEntry f;
        f.patch_a = int(rd.integer(e, path, "patch_a"));
        f.side_a = int(rd.integer(e, path, "side_a"));
        f.patch_b = int(rd.integer(e, path, "patch_b"));
        f.side_b = int(rd.integer(e, path, "side_b"));
        f.gap = rd.real(e, path, "gap");
        x.interfaces.push_back(f);
      }
    }
    r.patches = x;
  }

  if (const json* t = rd.maybe(j, "timings_s")) {
    if (!t->is_object()) rd.fail("timings_s", "must be an object");
    std::vector<std::string> order = rd.strings(j, "", "stages");
    std::set<std::string> listed(order.begin(), order.end());
    for (auto it = t->begin(); it != t->end(); ++it)  // stages missing from "stages": alphabetical, after
      if (it.key() != "total" && !listed.count(it.key())) order.push_back(it.key());
    for (const std::string& name : order) {
      auto it = t->find(name);
      if (it == t->end()) rd.fail("stages", "names '" + name + "' which timings_s lacks");
      r.timings_s.emplace_back(name, rd.real(*it, "timings_s." + name));
    }
    r.total_s = rd.opt_real(*t, "timings_s", "total");
  }
  r.peak_memory_mb = rd.opt_real(j, "", "peak_memory_mb");
  if (const json* a = rd.maybe(j, "stage_resources")) {  // absent in reports written before it existed
    if (!a->is_array()) rd.fail("stage_resources", "must be an array");
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string path = "stage_resources[" + std::to_string(i) + "]";
      const json& e = (*a)[i];
      StageResources s;
      s.stage = rd.text(e, path, "stage");
      s.wall_s = rd.real(e, path, "wall_s");
      s.cpu_s = rd.opt_real(e, path, "cpu_s");
      s.peak_memory_mb = rd.opt_real(e, path, "peak_memory_mb");
      r.stage_resources.push_back(s);
    }
  }
  if (const json* a = rd.maybe(j, "automatic_search")) {  // absent in reports written before it existed
    SearchReport x;
    x.winner = rd.text(*a, "automatic_search", "winner");
    x.reason = rd.text(*a, "automatic_search", "reason");
    x.screened = rd.boolean(*a, "automatic_search", "screened");
    if (const json* w = rd.maybe(*a, "width")) {
      if (!w->is_number_integer()) rd.fail("automatic_search.width", "must be an integer or null");
      x.width = w->get<long long>();
    }
    if (const json* e = rd.maybe(*a, "extremities")) {
      if (!e->is_string()) rd.fail("automatic_search.extremities", "must be a string or null");
      x.extremities = e->get<std::string>();
    }
    const json& list = rd.array(*a, "automatic_search", "candidates");
    for (size_t i = 0; i < list.size(); ++i) {
      const std::string path = "automatic_search.candidates[" + std::to_string(i) + "]";
      const json& c = list[i];
      SearchReport::Candidate y;
      y.label = rd.text(c, path, "label");
      y.status = rd.text(c, path, "status");
      if (const json* e = rd.maybe(c, "error")) {
        if (!e->is_string()) rd.fail(path + ".error", "must be a string or null");
        y.error = e->get<std::string>();
      }
      for (auto [key, out] : {std::pair{"inverted", &y.inverted},
                              std::pair{"folded_inside", &y.folded_inside}, std::pair{"blocks", &y.blocks}})
        if (const json* n = rd.maybe(c, key)) {
          if (!n->is_number_integer()) rd.fail(path + "." + key, "must be an integer or null");
          *out = n->get<long long>();
        }
      y.min_sj = rd.opt_real(c, path, "min_sj");
      y.mean_sj = rd.opt_real(c, path, "mean_sj");
      y.volume_error = rd.opt_real(c, path, "volume_error");
      y.input_to_hex = rd.opt_real(c, path, "input_to_hex");
      y.seconds = rd.opt_real(c, path, "seconds");
      if (const json* u = rd.maybe(c, "untangled")) {
        if (!u->is_boolean()) rd.fail(path + ".untangled", "must be a boolean or null");
        y.untangled = u->get<bool>();
      }
      x.candidates.push_back(y);
    }
    r.automatic_search = x;
  }
  if (const json* a = rd.maybe(j, "time_limit")) {  // absent in reports written before it existed
    TimeLimitReport x;
    x.seconds = rd.real(*a, "time_limit", "seconds");
    x.reached = rd.boolean(*a, "time_limit", "reached");
    x.stopped = rd.strings(*a, "time_limit", "stopped");
    r.time_limit = x;
  }
  r.warnings = rd.strings(j, "", "warnings");
  r.output_files = rd.strings(j, "", "output_files");
  return r;
}

RunReport read_report_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, std::string("not valid JSON (") + e.what() + ")");
  }
  return report_from_json(j, path);
}

double peak_memory_mb() {
  // The largest finished child counts too: TetGen runs in one (tetra/tetrahedralize.h).
  rusage children{};
  const double child_mb =
      getrusage(RUSAGE_CHILDREN, &children) == 0 && children.ru_maxrss > 0 ? double(children.ru_maxrss) / 1024.0 : 0.0;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream in(line.substr(6));
      double kb = 0;
      if (in >> kb) return std::max(kb / 1024.0, child_mb);
    }
  }
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0 && usage.ru_maxrss > 0)
    return std::max(double(usage.ru_maxrss) / 1024.0, child_mb);
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace hexsweep
