#include "shapes/robust_shapes.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "shapes/branching.h"
#include "shapes/procedural.h"
#include "shapes/swept_solid.h"

namespace hexsweep::shapes {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Config selecting z <= z0 as the minimum and z >= z1 as the maximum.
std::string z_ends(double z0, double z1, const std::string& what) {
  return "{\"description\": \"" + what +
         "\", \"min\": [{\"halfspace\": {\"normal\": [0, 0, 1], \"offset\": " + std::to_string(z0) +
         "}}], \"max\": [{\"halfspace\": {\"normal\": [0, 0, -1], \"offset\": " + std::to_string(-z1) +
         "}}]}";
}

}  // namespace

std::vector<RobustShape> robust_shapes() {
  std::vector<RobustShape> out;
  out.push_back({"twisted_bar", twisted_bar(1.0, 0.5, 6.0, 0.5 * kPi, 0.1),
                 z_ends(1e-3, 6 - 1e-3, "flat end face (z = 0) to flat end face (z = 6)")});
  out.push_back({"finned_tube", finned_tube(0.5, 5.0, 3.0, 0.2, 1.5),
                 z_ends(1e-3, 5 - 1e-3, "tube end (z = 0) to the fin's end (z = 5)")});
  out.push_back({"bulged_tube", bulged_tube(0.6, 6.0, 0.5, 0.6),
                 z_ends(1e-3, 6 - 1e-3, "flat end face (z = 0) to flat end face (z = 6)")});
  out.push_back({"round_u_tube", round_ended_u_tube(2.0, 0.8, 3.0, 0.5 * kPi, 0.6, 0.8),
                 "{\"description\": \"tip of the left dome to tip of the right dome (y = 0)\", "
                 "\"min\": [{\"all\": [{\"halfspace\": {\"normal\": [0, 1, 0], \"offset\": 0.1}}, "
                 "{\"halfspace\": {\"normal\": [1, 0, 0], \"offset\": 0}}]}], "
                 "\"max\": [{\"all\": [{\"halfspace\": {\"normal\": [0, 1, 0], \"offset\": 0.1}}, "
                 "{\"halfspace\": {\"normal\": [-1, 0, 0], \"offset\": 0}}]}]}"});
  out.push_back({"capsule", capsule(0.6, 2.4), z_ends(-0.52, 2.92, "tip (z = -0.6) to tip (z = 3.0)")});
  return out;
}

RobustShape robust_shape(const std::string& name) {
  for (RobustShape& s : robust_shapes())
    if (s.name == name) return s;
  throw std::out_of_range("no robust shape named " + name);
}

}  // namespace hexsweep::shapes

namespace hexsweep::shapes {

std::vector<RobustShape> branching_shapes() {
  std::vector<RobustShape> out;
  const std::string stem_bottom = R"({"halfspace": {"normal": [0, 0, 1], "offset": -1.75}})";
  const std::string tips = R"({"ball": {"center": [1.3, 0, 1.5], "radius": 0.5}}, {"ball": {"center": [-1.3, 0, 1.5], "radius": 0.5}})";
  out.push_back({"y_split", y_shape(0.08), "{\"min\": [" + stem_bottom + "], \"max\": [" + tips + "]}"});
  out.push_back({"y_merge", y_shape(0.08), "{\"min\": [" + tips + "], \"max\": [" + stem_bottom + "]}"});
  out.push_back({"trident",
                 capsule_union({{Vec3(0, 0, -1.5), Vec3(0, 0, 0), 0.55},
                                {Vec3(0, 0, 0), Vec3(1.4, 0, 1.4), 0.4},
                                {Vec3(0, 0, 0), Vec3(0, 0, 1.6), 0.4},
                                {Vec3(0, 0, 0), Vec3(-1.4, 0, 1.4), 0.4}},
                               0.1, 0.08),
                 R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -1.85}}],
                     "max": [{"ball": {"center": [1.4, 0, 1.4], "radius": 0.45}},
                             {"ball": {"center": [0, 0, 1.6], "radius": 0.45}},
                             {"ball": {"center": [-1.4, 0, 1.4], "radius": 0.45}}]})"});
  {
    // Arm 0 (along +x) to the four others: a 4-way split at the hub.
    std::ostringstream cfg;
    cfg << R"({"description": "arm 0 (+x) to the other four arms' tips", "min": [{"ball": {"center": [)"
        << star_arm_length(0) << R"(, 0, 0], "radius": 0.35}}], "max": [)";
    for (int k = 1; k < 5; ++k) {
      const double phi = 2 * kPi * k / 5, r = star_arm_length(k);
      cfg << (k > 1 ? ", " : "") << R"({"ball": {"center": [)" << r * std::cos(phi) << ", "
          << r * std::sin(phi) << R"(, 0], "radius": 0.35}})";
    }
    cfg << "]}";
    out.push_back({"star", star_shape(0.07), cfg.str()});
  }
  out.push_back({"ring", torus(3.0, 1.0, 24),
                 R"({"min": [{"halfspace": {"normal": [1, 0, 0], "offset": -3.7}}],
                     "max": [{"halfspace": {"normal": [-1, 0, 0], "offset": -3.7}}]})"});
  out.push_back({"hand", hand_shape(0.07),
                 R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": -1.4}}],
                     "max": [{"ball": {"center": [-1.17, 0, 3.6], "radius": 0.3}},
                             {"ball": {"center": [-0.39, 0, 4.0], "radius": 0.3}},
                             {"ball": {"center": [0.39, 0, 3.9], "radius": 0.3}},
                             {"ball": {"center": [1.17, 0, 3.4], "radius": 0.3}},
                             {"ball": {"center": [-2.2, 0, 2.0], "radius": 0.33}}]})"});
  return out;
}

}  // namespace hexsweep::shapes

namespace hexsweep::shapes {

std::vector<RobustShape> cut_shapes() {
  std::vector<RobustShape> out;
  out.push_back(
      {"theta", theta_shape(0.08),
       R"({"description": "one cut across the top bar, one across the bottom bar, u = 0 on their x < 0 sides",
                     "cuts": [{"point": [0, 1.5, 0], "normal": [1, 0, 0], "radius": 0.8},
                              {"point": [0, -1.5, 0], "normal": [1, 0, 0], "radius": 0.8}]})"});
  // A ring of 16 capsules (radius 0.6 around a circle of radius 3 in z = 0)
  // with arms out of its outer side at -60 and +60 degrees.
  std::vector<Capsule> ring;
  const int n = 16;
  auto at = [](double degrees, double radius) {
    const double a = degrees * kPi / 180;
    return Vec3(radius * std::cos(a), radius * std::sin(a), 0);
  };
  for (int i = 0; i < n; ++i) ring.push_back({at(360.0 * i / n, 3), at(360.0 * (i + 1) / n, 3), 0.6});
  for (double a : {-60.0, 60.0}) ring.push_back({at(a, 3), at(a, 4.6), 0.45});
  const Vec3 lo = at(-60, 4.95), hi = at(60, 4.95);
  std::ostringstream cfg;
  cfg << R"({"description": "cut across the ring at +x, u = 0 on its y < 0 side; the arm at -60 degrees a minimum, the one at +60 a maximum",)"
      << R"( "cuts": [{"point": [3, 0, 0], "normal": [0, 1, 0], "radius": 1.2}],)"
      << R"( "min": [{"ball": {"center": [)" << lo.x() << ", " << lo.y() << R"(, 0], "radius": 0.5}}],)"
      << R"( "max": [{"ball": {"center": [)" << hi.x() << ", " << hi.y() << R"(, 0], "radius": 0.5}}]})";
  out.push_back({"armed_ring", capsule_union(ring, 0.08, 0.09), cfg.str()});
  return out;
}

}  // namespace hexsweep::shapes
