#include "report/svg_mesh_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "report/html_text.h"

namespace hexsweep {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rgb {
  double r, g, b;
};

Rgb hsl(double h, double s, double l) {
  auto f = [&](double n) {
    const double k = std::fmod(n + h * 12.0, 12.0);
    const double a = s * std::min(l, 1.0 - l);
    return l - a * std::max(-1.0, std::min({k - 3.0, 9.0 - k, 1.0}));
  };
  return {f(0), f(8), f(4)};
}

std::string hex_colour(Rgb c) {
  auto q = [](double v) { return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", q(c.r), q(c.g), q(c.b));
  return buf;
}

Rgb block_rgb(int id) {
  if (id < 0) return {0.7, 0.7, 0.7};
  const double h = std::fmod(0.07 + 0.6180339887498949 * id, 1.0);
  return hsl(h, 0.62, 0.58);
}

// What a surface vertex is for the clustering: corners (where feature curves
// meet or end) stay exact, vertices on feature curves merge only with each
// other, the rest only within their block. Feature curves are block
// boundaries and sharp edges (normals more than ~40 degrees apart), so colours
// stay apart and boundary curves and creases stay in place.
struct VertexClass {
  std::vector<signed char> kind;  // 0 smooth block interior, 1 on a feature curve, 2 corner; -1 unused
  std::vector<int> block;         // a block of an incident quad
  std::vector<signed char> facing;  // dominant axis and sign of the vertex normal (0..5): keeps the two
                                    // sides of a crease or a thin part from merging into one cluster
};

VertexClass classify_vertices(const ReportPictures& p) {
  VertexClass c;
  const Eigen::Index nv = p.V.rows();
  c.kind.assign(size_t(nv), -1);
  c.block.assign(size_t(nv), -1);
  c.facing.assign(size_t(nv), 0);
  auto block_of = [&](Eigen::Index q) { return q < p.quad_block.size() ? p.quad_block(q) : -1; };
  std::vector<Eigen::Vector3d> normal(size_t(p.quads.rows()));
  for (Eigen::Index q = 0; q < p.quads.rows(); ++q) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k)
      n += Eigen::Vector3d(p.V.row(p.quads(q, k))).cross(Eigen::Vector3d(p.V.row(p.quads(q, (k + 1) % 4))));
    normal[size_t(q)] = n.normalized();
  }
  // Surface edge -> first quad seen; then whether the edge is a feature.
  std::unordered_map<long long, std::pair<Eigen::Index, bool>> edges;
  for (Eigen::Index q = 0; q < p.quads.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      const int a = p.quads(q, k), b = p.quads(q, (k + 1) % 4);
      c.kind[size_t(a)] = 0;
      c.block[size_t(a)] = block_of(q);
      const long long key = (long long)std::min(a, b) * (long long)nv + std::max(a, b);
      auto [it, inserted] = edges.emplace(key, std::make_pair(q, false));
      if (!inserted) {
        const Eigen::Index o = it->second.first;
        it->second.second = it->second.second || block_of(o) != block_of(q) ||
                            normal[size_t(o)].dot(normal[size_t(q)]) < 0.766;
      }
    }
  std::vector<Eigen::Vector3d> vertex_normal(size_t(nv), Eigen::Vector3d::Zero());
  for (Eigen::Index q = 0; q < p.quads.rows(); ++q)
    for (int k = 0; k < 4; ++k) vertex_normal[size_t(p.quads(q, k))] += normal[size_t(q)];
  for (size_t v = 0; v < size_t(nv); ++v) {
    Eigen::Index axis = 0;
    vertex_normal[v].cwiseAbs().maxCoeff(&axis);
    c.facing[v] = static_cast<signed char>(2 * axis + (vertex_normal[v][axis] < 0));
  }
  std::vector<int> feature_degree(size_t(nv), 0);
  for (const auto& [key, e] : edges)
    if (e.second) {
      ++feature_degree[size_t(key / nv)];
      ++feature_degree[size_t(key % nv)];
    }
  for (size_t v = 0; v < feature_degree.size(); ++v)
    if (feature_degree[v] > 0) c.kind[v] = feature_degree[v] == 2 ? 1 : 2;
  // Faces of inverted elements are what the reader looks for: keep them exact
  // (the first kMaxExactFaces of them, so the reduction still bounds the size).
  constexpr int kMaxExactFaces = 2000;
  int exact = 0;
  for (Eigen::Index q = 0; q < p.quad_value.size() && q < p.quads.rows() && exact < kMaxExactFaces; ++q)
    if (!(p.quad_value(q) > 0)) {
      ++exact;
      for (int k = 0; k < 4; ++k) c.kind[size_t(p.quads(q, k))] = 2;
    }
  return c;
}

// Map polygons through a vertex clustering of cell size h.
struct Clustered {
  Eigen::MatrixX3d V;
  std::vector<std::array<int, 4>> polygons;
  std::vector<int> block;
  std::vector<double> value;
};

Clustered cluster(const ReportPictures& p, const VertexClass& vc, double h, const Eigen::Vector3d& lo) {
  std::map<std::array<long long, 3>, int> cell_id;
  std::vector<int> vmap(size_t(p.V.rows()), -1);
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  auto map_vertex = [&](int v) {
    if (vmap[size_t(v)] >= 0) return vmap[size_t(v)];
    const Eigen::Vector3d c = ((p.V.row(v).transpose() - lo) / h).array().floor();
    const long long cell = (long long)(c.x()) * 2097152LL * 2097152LL + (long long)(c.y()) * 2097152LL + (long long)(c.z());
    const int kind = vc.kind[size_t(v)];
    const std::array<long long, 3> key{kind == 2 ? -1 : cell, kind, kind == 2 ? v : kind == 1 ? 0 : 8LL * vc.block[size_t(v)] + vc.facing[size_t(v)]};
    auto [it, inserted] = cell_id.emplace(key, int(sum.size()));
    if (inserted) {
      sum.push_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    sum[size_t(it->second)] += p.V.row(v).transpose();
    ++count[size_t(it->second)];
    return vmap[size_t(v)] = it->second;
  };
  Clustered out;
  std::map<std::array<int, 4>, int> seen;  // sorted polygon -> its index in out
  const bool has_value = p.quad_value.size() == p.quads.rows() && p.quads.rows() > 0;
  for (Eigen::Index q = 0; q < p.quads.rows(); ++q) {
    std::array<int, 4> poly{{-1, -1, -1, -1}};
    int n = 0;
    for (int k = 0; k < 4; ++k) {
      const int c = map_vertex(p.quads(q, k));
      if (n > 0 && poly[size_t(n - 1)] == c) continue;
      poly[size_t(n++)] = c;
    }
    if (n > 1 && poly[size_t(n - 1)] == poly[0]) --n;
    if (n == 4 && (poly[0] == poly[2] || poly[1] == poly[3])) continue;  // bow tie collapsed to a segment
    if (n < 3) continue;
    if (n == 3) poly[3] = -1;
    std::array<int, 4> key = poly;
    std::sort(key.begin(), key.end());
    const auto [it, inserted] = seen.emplace(key, int(out.polygons.size()));
    if (!inserted) {
      if (has_value) out.value[size_t(it->second)] = std::min(out.value[size_t(it->second)], p.quad_value(q));
      continue;
    }
    out.polygons.push_back(poly);
    out.block.push_back(q < p.quad_block.size() ? p.quad_block(q) : -1);
    if (has_value) out.value.push_back(p.quad_value(q));
  }
  out.V.resize(Eigen::Index(sum.size()), 3);
  for (size_t i = 0; i < sum.size(); ++i) out.V.row(Eigen::Index(i)) = sum[i].transpose() / count[i];
  return out;
}

// Keeps at most ~max_points points over all polylines (end points always kept).
std::vector<Eigen::MatrixX3d> thin_polylines(const std::vector<Eigen::MatrixX3d>& lines, size_t max_points) {
  size_t total = 0;
  for (const auto& l : lines) total += size_t(l.rows());
  const size_t step = std::max<size_t>(1, (total + max_points - 1) / std::max<size_t>(1, max_points));
  if (step == 1) return lines;
  std::vector<Eigen::MatrixX3d> out;
  for (const auto& l : lines) {
    std::vector<Eigen::Index> keep;
    for (Eigen::Index i = 0; i < l.rows(); i += Eigen::Index(step)) keep.push_back(i);
    if (keep.back() != l.rows() - 1) keep.push_back(l.rows() - 1);
    Eigen::MatrixX3d m(Eigen::Index(keep.size()), 3);
    for (size_t i = 0; i < keep.size(); ++i) m.row(Eigen::Index(i)) = l.row(keep[i]);
    out.push_back(std::move(m));
  }
  return out;
}

// Camera frame in world coordinates: right, up, towards the viewer.
struct Camera {
  Eigen::Vector3d right, up, toward;
};

Camera make_camera(const DisplayMesh& m, const SvgViewOptions& o) {
  // Principal axes of the bounding box extents: longest -> screen x, next -> screen y.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  auto grow = [&](const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) grow(m.V.row(i).transpose());
  for (const auto* set : {&m.block_edges, &m.singular_edges})
    for (const auto& l : *set)
      for (Eigen::Index i = 0; i < l.rows(); ++i) grow(l.row(i).transpose());
  const Eigen::Vector3d ext = hi - lo;
  std::array<int, 3> axis{{0, 1, 2}};
  std::stable_sort(axis.begin(), axis.end(), [&](int a, int b) { return ext[a] > ext[b]; });
  Eigen::Vector3d ex = Eigen::Vector3d::Unit(axis[0]), ey = Eigen::Vector3d::Unit(axis[1]);
  Eigen::Vector3d ez = ex.cross(ey);
  const double az = o.azimuth_deg * kPi / 180.0, el = o.elevation_deg * kPi / 180.0;
  // Orbit: rotate about the up axis (ey) by az, then tilt by el.
  Camera c;
  c.toward = (std::cos(el) * (std::cos(az) * ez + std::sin(az) * ex) + std::sin(el) * ey).normalized();
  c.right = ey.cross(c.toward);
  if (c.right.norm() < 1e-9) c.right = ex;
  c.right.normalize();
  c.up = c.toward.cross(c.right).normalized();
  return c;
}

struct DepthBuffer {
  int w, h;
  std::vector<float> depth;
  DepthBuffer(int w_, int h_) : w(w_), h(h_), depth(size_t(w_) * size_t(h_), -1e30f) {}
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int x1 = std::min(w - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int y1 = std::min(h - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::fabs(area) < 1e-12) return;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double w0 = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / area;
        const double w1 = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < -1e-3 || w1 < -1e-3 || w2 < -1e-3) continue;
        const float z = float(w0 * a.z() + w1 * b.z() + w2 * c.z());
        float& d = depth[size_t(y) * size_t(w) + size_t(x)];
        d = std::max(d, z);
      }
  }
  // Farthest surface depth around pixel (x, y): a point counts as hidden only
  // if the surface covers it in the whole 3x3 neighbourhood, so edges on
  // polygon borders and along silhouettes (grazing depth) stay visible.
  float at(double x, double y) const {
    const int cx = int(std::floor(x)), cy = int(std::floor(y));
    float best = 1e30f;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int X = cx + dx, Y = cy + dy;
        if (X < 0 || Y < 0 || X >= w || Y >= h) return -1e30f;  // off-screen: nothing in front
        best = std::min(best, depth[size_t(Y) * size_t(w) + size_t(X)]);
      }
    return best;
  }
};

}  // namespace

std::string block_colour(int id, double brightness) {
  Rgb c = block_rgb(id);
  return hex_colour({c.r * brightness, c.g * brightness, c.b * brightness});
}

DisplayMesh reduce_for_display(const ReportPictures& p, int max_faces) {
  DisplayMesh d;
  d.source_faces = p.quads.rows();
  d.block_edges = thin_polylines(p.block_edges, 6000);
  d.singular_edges = thin_polylines(p.singular_edges, 3000);
  if (p.quads.rows() <= max_faces) {
    // Keep the original quads; only referenced vertices matter for the camera fit.
    std::vector<int> vmap(size_t(p.V.rows()), -1);
    int n = 0;
    for (Eigen::Index q = 0; q < p.quads.rows(); ++q)
      for (int k = 0; k < 4; ++k)
        if (vmap[size_t(p.quads(q, k))] < 0) vmap[size_t(p.quads(q, k))] = n++;
    d.V.resize(n, 3);
    for (Eigen::Index v = 0; v < p.V.rows(); ++v)
      if (vmap[size_t(v)] >= 0) d.V.row(vmap[size_t(v)]) = p.V.row(v);
    for (Eigen::Index q = 0; q < p.quads.rows(); ++q) {
      d.polygons.push_back({vmap[size_t(p.quads(q, 0))], vmap[size_t(p.quads(q, 1))], vmap[size_t(p.quads(q, 2))],
                            vmap[size_t(p.quads(q, 3))]});
      d.block.push_back(q < p.quad_block.size() ? p.quad_block(q) : -1);
      if (p.quad_value.size() == p.quads.rows()) d.value.push_back(p.quad_value(q));
    }
    return d;
  }
  // Bisect the cluster cell size so the polygon count lands just under max_faces.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (Eigen::Index q = 0; q < p.quads.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      lo = lo.cwiseMin(p.V.row(p.quads(q, k)).transpose());
      hi = hi.cwiseMax(p.V.row(p.quads(q, k)).transpose());
    }
  const double diag = std::max((hi - lo).norm(), 1e-300);
  double coarse = diag / 4, fine = diag / 4096;
  const VertexClass classes = classify_vertices(p);
  Clustered best = cluster(p, classes, coarse, lo);
  for (int it = 0; it < 14; ++it) {
    const double h = std::sqrt(coarse * fine);
    Clustered c = cluster(p, classes, h, lo);
    if (int(c.polygons.size()) <= max_faces) {
      coarse = h;
      best = std::move(c);
    } else {
      fine = h;
    }
  }
  d.V = std::move(best.V);
  d.polygons = std::move(best.polygons);
  d.block = std::move(best.block);
  d.value = std::move(best.value);
  return d;
}

std::string render_mesh_svg(const DisplayMesh& m, const SvgViewOptions& o) {
  const int W = o.width, H = o.height;
  std::ostringstream svg;
  svg << "<svg class=\"view\" viewBox=\"0 0 " << W << ' ' << H << "\" width=\"" << W << "\" height=\"" << H
      << "\" role=\"img\"><title>" << html::escape(o.title) << "</title>";
  if (m.polygons.empty() && m.block_edges.empty() && m.singular_edges.empty()) {
    svg << "<text x=\"" << W / 2 << "\" y=\"" << H / 2 << "\" text-anchor=\"middle\" class=\"muted\">no geometry</text></svg>";
    return svg.str();
  }
  const Camera cam = make_camera(m, o);

  // Screen placement: fit every point with a margin, y down.
  auto project = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.dot(cam.right), -p.dot(cam.up), p.dot(cam.toward)); };
  std::vector<Eigen::Vector3d> P(size_t(m.V.rows()));
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  auto grow = [&](const Eigen::Vector3d& s) {
    lo = lo.cwiseMin(s.head<2>());
    hi = hi.cwiseMax(s.head<2>());
  };
  for (Eigen::Index i = 0; i < m.V.rows(); ++i) grow(P[size_t(i)] = project(m.V.row(i).transpose()));
  for (const auto* set : {&m.block_edges, &m.singular_edges})
    for (const auto& l : *set)
      for (Eigen::Index i = 0; i < l.rows(); ++i) grow(project(l.row(i).transpose()));
  const double margin = 10;
  const double span = std::max({(hi.x() - lo.x()) / (W - 2 * margin), (hi.y() - lo.y()) / (H - 2 * margin), 1e-300});
  const double scale = 1.0 / span;
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  auto to_screen = [&](const Eigen::Vector3d& s) {
    return Eigen::Vector3d(W / 2.0 + (s.x() - centre.x()) * scale, H / 2.0 + (s.y() - centre.y()) * scale, s.z() * scale);
  };
  for (auto& s : P) s = to_screen(s);

  // Front-facing polygons, far to near.
  struct Face {
    int index;
    double depth;
    double shade;
  };
  const Eigen::Vector3d light = (cam.toward + 0.45 * cam.up - 0.3 * cam.right).normalized();
  std::vector<Face> faces;
  DepthBuffer zbuf(W, H);
  for (size_t f = 0; f < m.polygons.size(); ++f) {
    const auto& poly = m.polygons[f];
    const int n = poly[3] < 0 ? 3 : 4;
    Eigen::Vector3d normal = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k) {  // Newell's normal: robust for non-planar quads
      const Eigen::Vector3d a = m.V.row(poly[size_t(k)]).transpose(), b = m.V.row(poly[size_t((k + 1) % n)]).transpose();
      normal += a.cross(b);
      centroid += a;
    }
    if (normal.norm() == 0 || normal.dot(cam.toward) <= 0) continue;  // back face or degenerate
    normal.normalize();
    faces.push_back({int(f), (centroid / n).dot(cam.toward), 0.38 + 0.62 * std::max(0.0, normal.dot(light))});
    for (int k = 1; k + 1 < n; ++k) zbuf.triangle(P[size_t(poly[0])], P[size_t(poly[size_t(k)])], P[size_t(poly[size_t(k + 1)])]);
  }
  std::stable_sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.depth < b.depth; });

  const bool blocks = o.style == SvgViewOptions::Style::blocks;
  // Polygons of a reduced mesh are not mesh faces: draw their mesh lines only when exact.
  const bool mesh_lines = blocks && m.source_faces == (long long)m.polygons.size();
  svg << "<g stroke-linejoin=\"round\" stroke-width=\"" << (mesh_lines ? "0.35" : "0.4") << "\">";
  for (const Face& f : faces) {
    const auto& poly = m.polygons[size_t(f.index)];
    const int n = poly[3] < 0 ? 3 : 4;
    std::string fill, stroke;
    if (blocks) {
      const Rgb c = block_rgb(m.block[size_t(f.index)]);
      fill = hex_colour({c.r * f.shade, c.g * f.shade, c.b * f.shade});
      stroke = hex_colour({c.r * f.shade * 0.55, c.g * f.shade * 0.55, c.b * f.shade * 0.55});
    } else {
      const double g = 0.5 + 0.45 * f.shade;
      fill = hex_colour({g, g, g * 1.02});
    }
    svg << "<path d=\"M";
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d& s = P[size_t(poly[size_t(k)])];
      svg << (k ? " " : "") << html::coord(s.x()) << ' ' << html::coord(s.y());
    }
    svg << "Z\" fill=\"" << fill << '"';
    svg << " stroke=\"" << (mesh_lines ? stroke : fill) << '"';  // fill colour: hides hairline gaps
    svg << "/>";
  }
  svg << "</g>";

  // Edges: split into short pieces, each visible iff not behind the depth buffer.
  if (!blocks) {
    const double eps = 0.004 * std::sqrt(double(W) * W + double(H) * H) + 1.5;
    auto draw = [&](const std::vector<Eigen::MatrixX3d>& lines, const char* cls) {
      std::ostringstream shown, hidden;
      for (const auto& l : lines) {
        int previous = -1;  // visibility of the previous piece of this polyline (-1: none)
        for (Eigen::Index i = 0; i + 1 < l.rows(); ++i) {
          const Eigen::Vector3d a = to_screen(project(l.row(i).transpose()));
          const Eigen::Vector3d b = to_screen(project(l.row(i + 1).transpose()));
          const int pieces = std::clamp(int(std::ceil((b - a).head<2>().norm() / 3.0)), 1, 400);
          for (int k = 0; k < pieces; ++k) {
            const Eigen::Vector3d s = a + (b - a) * (double(k) / pieces);
            const Eigen::Vector3d e = a + (b - a) * (double(k + 1) / pieces);
            const Eigen::Vector3d mid = 0.5 * (s + e);
            const bool visible = mid.z() + eps >= zbuf.at(mid.x(), mid.y());
            std::ostringstream& out = visible ? shown : hidden;
            if (previous != int(visible)) out << 'M' << html::coord(s.x()) << ' ' << html::coord(s.y());
            out << 'L' << html::coord(e.x()) << ' ' << html::coord(e.y());
            previous = int(visible);
          }
        }
      }
      if (!hidden.str().empty()) svg << "<path class=\"" << cls << " hidden\" d=\"" << hidden.str() << "\"/>";
      if (!shown.str().empty()) svg << "<path class=\"" << cls << "\" d=\"" << shown.str() << "\"/>";
    };
    draw(m.block_edges, "block-edge");
    draw(m.singular_edges, "singular-edge");
  }
  svg << "</svg>";
  return svg.str();
}

}  // namespace hexsweep
