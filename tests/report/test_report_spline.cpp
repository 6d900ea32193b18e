// Report pieces of a multipatch (outer faces, patch edges, singular patch
// edges, worst points) and the 3D view's encoded geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "report/report_spline.h"
#include "report/view_data.h"
#include "spline/spline_eval.h"

namespace hexsweep {
namespace {

// Trilinear box [x0, x0+1] x [0,1] x [0,1]; `mirror` flips z (a left-handed patch).
SplineVolume unit_box(double x0, bool mirror = false) {
  SplineVolume v;
  for (auto& kv : v.basis) kv = KnotVector{1, {0, 0, 1, 1}};
  v.control_points.resize(8, 3);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) v.control_points.row(v.index(i, j, k)) << x0 + i, j, mirror ? -k : k;
  return v;
}

Multipatch two_boxes(bool mirror_second = false) {
  Multipatch mp;
  mp.patches = {unit_box(0), unit_box(1, mirror_second)};
  mp.interfaces.push_back({0, side_u1, 1, side_u0, {{0, 1, 2}}, {{true, true, true}}});
  for (int s = 0; s < 6; ++s) {
    if (s != side_u1) mp.boundary.push_back({0, s});
    if (s != side_u0) mp.boundary.push_back({1, s});
  }
  return mp;
}

// Signed volume enclosed by the quads (divergence theorem): positive when they face outwards.
double enclosed_volume(const ReportPictures& p, int patch) {
  double vol = 0;
  for (Eigen::Index q = 0; q < p.quads.rows(); ++q) {
    if (p.quad_block(q) != patch) continue;
    const Eigen::Vector3d a = p.V.row(p.quads(q, 0)), b = p.V.row(p.quads(q, 1)), c = p.V.row(p.quads(q, 2)),
                          d = p.V.row(p.quads(q, 3));
    vol += a.dot(b.cross(c)) / 6 + a.dot(c.cross(d)) / 6;
  }
  return vol;
}

TEST(ReportSpline, OuterFacesEdgesAndSingularEdgesOfTwoBoxes) {
  const ReportPictures p = report_pictures_from_multipatch(two_boxes(), 10 * 16);
  EXPECT_EQ(p.block_label, "patch");
  // 10 outer faces, n = floor(sqrt(160 / 10)) = 4: 16 quads each.
  EXPECT_EQ(p.quads.rows(), 160);
  ASSERT_EQ(p.quad_value.size(), 160);
  EXPECT_NEAR(p.quad_value.minCoeff(), 1.0, 1e-12);  // boxes: scaled Jacobian 1 everywhere
  // Shared vertices are welded into one closed quad surface of genus 0:
  // V - E + F = 2 with E = 2F, so V = F + 2.
  EXPECT_EQ(p.V.rows(), 160 + 2);
  EXPECT_NEAR(enclosed_volume(p, 0) + enclosed_volume(p, 1), 2.0, 1e-12);
  // 12 + 12 - 4 distinct patch edges; the 4 on the shared face have valence 2 on the boundary
  // (regular), the other 16 valence 1 (singular).
  EXPECT_EQ(p.block_edges.size(), 20u);
  EXPECT_EQ(p.singular_edges.size(), 16u);
}

TEST(ReportSpline, LeftHandedPatchFacesStillPointOutwards) {
  // No topology in the "file": every side is drawn. A mirrored (left-handed) box
  // encloses its volume outwards like a right-handed one, and shows det J < 0.
  for (bool mirror : {false, true}) {
    Multipatch mp;
    mp.patches = {unit_box(0, mirror)};
    const ReportPictures p = report_pictures_from_multipatch(mp, 6 * 9);
    EXPECT_EQ(p.quads.rows(), 6 * 9);
    EXPECT_NEAR(enclosed_volume(p, 0), 1.0, 1e-12) << "mirror " << mirror;
    EXPECT_NEAR(p.quad_value.minCoeff(), mirror ? -1.0 : 1.0, 1e-12);
    EXPECT_TRUE(p.singular_edges.empty());  // no topology: no base complex to speak of
  }
}

TEST(ReportSpline, WorstPoints) {
  SplineVolume v = unit_box(0);
  v.control_points.row(v.index(1, 1, 1)) << -0.5, 1, 1;  // fold the corner back past x = 0
  const WorstPoint w = min_det_point(v, 8);
  EXPECT_LT(w.value, 0);
  Eigen::Matrix3d J;
  evaluate_jacobian(v, Vec3(w.parameter[0], w.parameter[1], w.parameter[2]), J);
  EXPECT_DOUBLE_EQ(J.determinant(), w.value);
  const Vec3 x = evaluate(v, Vec3(w.parameter[0], w.parameter[1], w.parameter[2]));
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(w.position[size_t(k)], x[k]);

  Multipatch mp;
  mp.patches = {unit_box(0), v};
  mp.quality.resize(2);
  mp.quality[1].status = "negative";
  mp.quality[1].negative_point = Vec3(1, 1, 1);
  PatchesReport pr;
  pr.per_patch.resize(2);
  pr.per_patch[0].id = 0;
  pr.per_patch[0].status = "certified";
  pr.per_patch[1].id = 1;
  pr.per_patch[1].status = "negative";
  add_worst_points(mp, pr);
  EXPECT_FALSE(pr.per_patch[0].worst_point.has_value());
  ASSERT_TRUE(pr.per_patch[1].worst_point.has_value());
  EXPECT_EQ(pr.per_patch[1].worst_point->what, "det J <= 0 (witness)");
  EXPECT_EQ(pr.per_patch[1].worst_point->position[0], -0.5);
  EXPECT_LE(pr.per_patch[1].worst_point->value, 0);
}

std::vector<unsigned char> unbase64(const std::string& s) {
  static const std::string abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    v = (v << 6) | unsigned(abc.find(c));
    bits += 6;
    if (bits >= 8) out.push_back((unsigned char)((v >> (bits - 8)) & 255)), bits -= 8;
  }
  return out;
}

TEST(ViewData, Base64AndQuantizedPositionsDecodeBack) {
  EXPECT_EQ(base64("Man", 3), "TWFu");
  EXPECT_EQ(base64("Ma", 2), "TWE=");
  EXPECT_EQ(base64("M", 1), "TQ==");
  const ReportPictures p = report_pictures_from_multipatch(two_boxes(), 160);
  const DisplayMesh m = reduce_for_display(p, 1000);
  const nlohmann::json j = view_data_json(m, p, "patch-table");
  EXPECT_EQ(j["table"], "patch-table");
  EXPECT_EQ(j["faces"], 160);
  EXPECT_EQ(j["positions"]["type"], "u16");
  const std::vector<unsigned char> bytes = unbase64(j["positions"]["data"]);
  ASSERT_EQ(bytes.size(), size_t(m.V.rows()) * 6);
  double worst = 0;
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int q = bytes[size_t(6 * i + 2 * k)] | bytes[size_t(6 * i + 2 * k + 1)] << 8;
      const double x = j["origin"][k].get<double>() + q * j["scale"][k].get<double>();
      worst = std::max(worst, std::abs(x - m.V(i, k)));
    }
  EXPECT_LT(worst, 2.0 / 65535);  // half a step of the 2-unit box side, with margin
  // Values: 1e-4 steps of the scaled Jacobian.
  EXPECT_EQ(j["value"]["type"], "i16");
  const std::vector<unsigned char> vb = unbase64(j["value"]["data"]);
  ASSERT_EQ(vb.size(), 2u * 160);
  EXPECT_EQ(int16_t(vb[0] | vb[1] << 8), 10000);
}

}  // namespace
}  // namespace hexsweep
