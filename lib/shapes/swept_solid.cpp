#include "shapes/swept_solid.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hexsweep::shapes {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Ramanujan's approximation of an ellipse's perimeter.
double ellipse_perimeter(double a, double b) {
  a = std::abs(a), b = std::abs(b);
  return kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

// End zone geometry at distance d (0 at the end face / tip, `size` where the
// plain section starts): the quarter-circle angle phi in [0, pi/2].
double end_angle(const SweptEnd& e, double d) {
  if (e.kind == SweptEnd::Kind::flat || !(e.size > 0)) return 0.5 * kPi;
  return std::acos(std::clamp(1.0 - d / e.size, 0.0, 1.0));
}

TubeSection shaped(TubeSection s, const SweptEnd& e, double d) {
  if (e.kind == SweptEnd::Kind::flat || !(e.size > 0) || d >= e.size) return s;
  const double phi = end_angle(e, d);
  if (e.kind == SweptEnd::Kind::fillet) {
    const double shrink = std::min(e.size, std::min(s.a, s.b)) * (1 - std::sin(phi));
    s.a -= shrink;
    s.b -= shrink;
  } else {
    s.a *= std::sin(phi);
    s.b *= std::sin(phi);
  }
  return s;
}

}  // namespace

SurfaceMesh swept_solid(const std::function<Vec3(double)>& curve, double length,
                        const std::function<TubeSection(double)>& section, SweptEnd start, SweptEnd end,
                        int around) {
  around = std::max(8, around);
  auto zone = [&](const SweptEnd& e) {
    return e.kind == SweptEnd::Kind::flat ? 0.0 : std::clamp(e.size, 0.0, length / 2);
  };
  start.size = zone(start);
  end.size = zone(end);
  auto edge_at = [&](double s) {
    const TubeSection q = section(std::clamp(s, 0.0, length));
    return ellipse_perimeter(q.a, q.b) / around;
  };
  // Arc-length samples: end zones at equal angle steps (quarter circle of the
  // fillet or dome meridian), the body at the local circumferential edge.
  std::vector<double> s_samples;
  auto add_zone = [&](const SweptEnd& e, bool at_start) {
    if (!(e.size > 0)) return;
    const double s_edge = at_start ? e.size : length - e.size;
    const TubeSection q = section(s_edge);
    const double meridian =
        0.5 * kPi * (e.kind == SweptEnd::Kind::fillet ? e.size : 0.5 * (e.size + 0.5 * (q.a + q.b)));
    const int steps = std::max(3, int(std::ceil(meridian / edge_at(s_edge))));
    // A round end stops one step short of the tip: the last ring is closed by a small disk.
    const int first = e.kind == SweptEnd::Kind::round ? 1 : 0;
    std::vector<double> z;
    for (int k = first; k < steps; ++k) {
      const double phi = 0.5 * kPi * k / steps;
      z.push_back(e.size * (1 - std::cos(phi)));
    }
    if (at_start)
      for (double d : z) s_samples.push_back(d);
    else
      for (auto it = z.rbegin(); it != z.rend(); ++it) s_samples.push_back(length - *it);
  };
  add_zone(start, true);
  add_zone(end, false);
  const double body0 = start.size, body1 = length - end.size;
  {
    std::vector<double> body{body0};
    while (body.back() < body1) body.push_back(body.back() + edge_at(body.back()));
    if (body.size() < 3) body = {body0, 0.5 * (body0 + body1), body1};
    // Stretch the samples onto [body0, body1] exactly.
    const double span = body.back() - body0;
    for (double x : body) s_samples.push_back(body0 + (x - body0) * (body1 - body0) / span);
  }
  std::sort(s_samples.begin(), s_samples.end());
  s_samples.erase(std::unique(s_samples.begin(), s_samples.end(),
                              [&](double x, double y) { return std::abs(x - y) < 1e-9 * length; }),
                  s_samples.end());
  std::vector<double> ts;
  ts.reserve(s_samples.size());
  const double s0 = s_samples.front(), s1 = s_samples.back();
  for (double s : s_samples) ts.push_back((s - s0) / (s1 - s0));
  auto curve_t = [&](double t) { return curve(s0 + t * (s1 - s0)); };
  auto section_t = [&](double t) {
    const double s = s0 + t * (s1 - s0);
    TubeSection q = section(s);
    q = shaped(q, start, s);
    q = shaped(q, end, length - s);
    return q;
  };
  return tube_through(curve_t, section_t, ts, around);
}

SurfaceMesh twisted_bar(double a, double b, double length, double twist, double fillet, int around) {
  const SweptEnd ends{fillet > 0 ? SweptEnd::Kind::fillet : SweptEnd::Kind::flat, fillet};
  return swept_solid([](double s) { return Vec3(0, 0, s); }, length,
                     [=](double s) {
                       return TubeSection{a, b, twist * s / length, 0.0};
                     },
                     ends, ends, around);
}

SurfaceMesh capsule(double r, double length, int around) {
  const SweptEnd dome{SweptEnd::Kind::round, r};
  return swept_solid([r](double s) { return Vec3(0, 0, s - r); }, length + 2 * r,
                     [r](double) {
                       return TubeSection{r, r, 0.0, 0.0};
                     },
                     dome, dome, around);
}

SurfaceMesh finned_tube(double r, double length, double fin_width, double fin_thickness, double transition,
                        int around) {
  return swept_solid(
      [](double s) { return Vec3(0, 0, s); }, length,
      [=](double s) {
        const double w = smoothstep((s - (length - transition)) / transition);
        return TubeSection{r + w * (0.5 * fin_width - r), r + w * (0.5 * fin_thickness - r), 0.0, 0.0};
      },
      SweptEnd{}, SweptEnd{}, around);
}

SurfaceMesh bulged_tube(double r, double length, double bulge, double width, int around) {
  return swept_solid([](double s) { return Vec3(0, 0, s); }, length,
                     [=](double s) {
                       const double b1 = std::exp(-std::pow((s - length / 3) / width, 2));
                       const double b2 = std::exp(-std::pow((s - 2 * length / 3) / width, 2));
                       return TubeSection{r + 0.5 * bulge * (b1 + b2), r, 0.0, 0.5 * bulge * (b1 - b2)};
                     },
                     SweptEnd{}, SweptEnd{}, around);
}

SurfaceMesh round_ended_u_tube(double R, double r, double leg, double twist, double aspect, double dome,
                               int around) {
  const double arc = kPi * R, total = 2 * leg + arc;
  auto curve = [=](double s) {
    if (s <= leg) return Vec3(-R, s, 0);
    if (s <= leg + arc) {
      const double phi = kPi - (s - leg) / R;
      return Vec3(R * std::cos(phi), leg + R * std::sin(phi), 0);
    }
    return Vec3(R, leg - (s - leg - arc), 0);
  };
  const SweptEnd end{SweptEnd::Kind::round, dome};
  return swept_solid(
      curve, total,
      [=](double s) {
        return TubeSection{r, aspect * r, twist * s / total, 0.0};
      },
      end, end, around);
}

}  // namespace hexsweep::shapes
