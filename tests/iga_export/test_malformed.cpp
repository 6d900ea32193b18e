// Strict readers: malformed files (bad XML, wrong counts, decreasing knots,
// control-point count not matching the knots, NaN, bad indices, truncation,
// random byte damage) give InputError naming the file, never a crash or a
// silently wrong multipatch. Also (re)generates and checks the committed seed
// corpus in tests/data/iga/seeds (the fuzzers' starting points).
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "iga_export/geopdes_txt.h"
#include "iga_export/gismo_xml.h"
#include "iga_export/hdf5_layout.h"
#include "iga_export/mfem_nurbs.h"
#include "iga_export/multipatch_io.h"
#include "iga_test_shapes.h"
#include "mesh/error.h"

using namespace hexsweep;

namespace {

using Reader = std::function<Multipatch(const std::string&, const std::string&)>;

// Two trilinear-then-quadratic cubes side by side, the second one turned so the
// interface has a swapped and a reversed direction.
Multipatch two_cubes() {
  Multipatch mp;
  SplineVolume a;
  a.basis = {test::knots(2, {0, 0, 0, 0.5, 1, 1, 1}), test::knots(1, {0, 0, 1, 1}), test::knots(1, {0, 0, 1, 1})};
  a.control_points.resize(4 * 2 * 2, 3);
  const std::vector<double> g = test::greville(a.basis[0]);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 4; ++i) a.control_points.row(a.index(i, j, k)) << g[size_t(i)], j + 0.1 * g[size_t(i)] * k, k;
  mp.patches.push_back(a);
  SplineVolume b = a;
  for (Eigen::Index r = 0; r < b.control_points.rows(); ++r) b.control_points(r, 0) = 2.0 - b.control_points(r, 0);
  // b mirrored in x: reverse u to make it right-handed again, then swap v and w (with a flip).
  b = test::transform_patch(b, {0, 1, 2}, {true, false, false});
  b = test::transform_patch(b, {0, 2, 1}, {false, true, false});
  b.weights = Eigen::VectorXd::Constant(b.control_points.rows(), 1.0);
  b.weights[3] = 0.75;  // rational, away from the interface face
  mp.patches.push_back(b);
  const auto ids = iga::corner_ids_from_geometry(mp, 1e-12);
  EXPECT_TRUE(iga::topology_from_corner_ids(ids, mp.interfaces, mp.boundary));
  EXPECT_EQ(mp.interfaces.size(), 1u);
  return mp;
}

std::string seed_dir() { return std::string(HEXSWEEP_TEST_DATA_DIR) + "/iga/seeds/"; }

void expect_input_error(const Reader& read, const std::string& text, const std::string& label) {
  try {
    read(text, "damaged.file");
    ADD_FAILURE() << label << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("damaged.file: ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "error is not one line: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << label << ": wrong exception type: " << e.what();
  }
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "mutation anchor not found: " << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(Seeds, CommittedSeedsMatchTheWritersAndParse) {
  const Multipatch mp = two_cubes();
  for (const char* ext : {".xml", ".mfem", ".txt", ".h5"}) {
    const std::string path = seed_dir() + "two_cubes" + ext;
    const std::string fresh = test::temp_path(std::string("seed") + ext);
    write_multipatch(fresh, mp);
    if (std::getenv("HEXSWEEP_WRITE_SEEDS")) write_multipatch(path, mp);
    EXPECT_EQ(test::slurp(path), test::slurp(fresh)) << path << " differs from the writer's output";
    const Multipatch back = read_multipatch(path);
    EXPECT_EQ(back.patches.size(), 2u);
    EXPECT_EQ(test::canonical_set(back.interfaces), test::canonical_set(mp.interfaces)) << ext;
    EXPECT_EQ(back.boundary.size(), 10u);
  }
}

TEST(Malformed, GeoPDEs) {
  const std::string ok = test::slurp(seed_dir() + "two_cubes.txt");
  ASSERT_NO_THROW(read_geopdes_txt(ok, "ok"));
  const Reader r = read_geopdes_txt;
  expect_input_error(r, "", "empty");
  expect_input_error(r, "# nurbs mesh v.2.1\nhello\n", "garbage header");
  expect_input_error(r, replace_once(ok, "3 3 2 1 1", "3 3 999999999 1 1"), "huge patch count");
  expect_input_error(r, replace_once(ok, "3 3 2 1 1", "2 2 2 1 1"), "2D");
  expect_input_error(r, replace_once(ok, "0 0 0 0.5 1 1 1", "0 0 0 0.5 0.25 1 1"), "decreasing knots");
  expect_input_error(r, replace_once(ok, "0 0 0 0.5 1 1 1", "0 0 0 0.5 1 1"), "knot count");
  expect_input_error(r, replace_once(ok, "0 0 0 0.5 1 1 1", "0 0 0.1 0.5 1 1 1"), "not clamped");
  expect_input_error(r, replace_once(ok, "4 2 2", "5 2 2"), "control point count");
  expect_input_error(r, replace_once(ok, "0 0.25 0.75", "0 nan 0.75"), "NaN");
  expect_input_error(r, replace_once(ok, "0 0.25 0.75", "0 inf 0.75"), "inf");
  expect_input_error(r, replace_once(ok, "1 1 1 0.75 1 1 1 1", "1 1 1 -0.75 1 1 1 1"), "negative weight");
  expect_input_error(r, replace_once(ok, "INTERFACE 1\n1 2", "INTERFACE 1\n1 7"), "side 7");
  expect_input_error(r, replace_once(ok, "INTERFACE 1\n1 2", "INTERFACE 1\n3 2"), "patch 3");
  expect_input_error(r, replace_once(ok, "BOUNDARY 1\n1\n", "BOUNDARY 1\n2\n"), "boundary count");
  expect_input_error(r, replace_once(ok, "BOUNDARY 2\n1\n1 ", "BOUNDARY 2\n1\n1 2"), "face twice");
  expect_input_error(r, ok.substr(0, ok.size() / 2), "truncated");
}

TEST(Malformed, GismoXml) {
  const std::string ok = test::slurp(seed_dir() + "two_cubes.xml");
  ASSERT_NO_THROW(read_gismo_xml(ok, "ok"));
  const Reader r = read_gismo_xml;
  expect_input_error(r, "", "empty");
  expect_input_error(r, "not xml at all", "not xml");
  expect_input_error(r, ok.substr(0, ok.size() - 20), "unclosed");
  expect_input_error(r, "<xml><Geometry type=\"TensorBSpline3\"/></xml>", "no basis");
  expect_input_error(r, replace_once(ok, "0 0 0 0.5 1 1 1", "0 0 0 0.5 0.2 1 1"), "decreasing knots");
  expect_input_error(r, replace_once(ok, "<KnotVector degree=\"2\">", "<KnotVector>"), "no degree");
  expect_input_error(r, replace_once(ok, "<KnotVector degree=\"2\">", "<KnotVector degree=\"2\" format=\"b64float64\">"), "b64");
  expect_input_error(r, replace_once(ok, "0.25 0 0\n", "0.25 0\n"), "coef count");
  expect_input_error(r, replace_once(ok, "0.25 0 0\n", "0.25 nan 0\n"), "NaN");
  expect_input_error(r, replace_once(ok, "0 2 1 1 ", "0 2 7 1 "), "unknown patch id");
  expect_input_error(r, replace_once(ok, "0 2 1 1 ", "0 2 1 "), "interface record length");
  expect_input_error(r, replace_once(ok, "id_range\">0 1", "id_range\">0 5"), "id range");
  expect_input_error(r, replace_once(ok, "<weights>", "<weights>0 "), "weight count");
}

TEST(Malformed, MfemNurbs) {
  const std::string ok = test::slurp(seed_dir() + "two_cubes.mfem");
  ASSERT_NO_THROW(read_mfem_nurbs(ok, "ok"));
  const Reader r = read_mfem_nurbs;
  expect_input_error(r, "", "empty");
  expect_input_error(r, "MFEM mesh v1.0\n", "not NURBS");
  expect_input_error(r, replace_once(ok, "elements\n2\n1 5", "elements\n2\n1 4"), "not a cube");
  expect_input_error(r, replace_once(ok, "vertices\n12", "vertices\n5"), "vertex count");
  expect_input_error(r, replace_once(ok, "2 4 0 0 0 0.5 1 1 1", "2 4 0 0 0 0.5 0.1 1 1"), "decreasing knots");
  expect_input_error(r, replace_once(ok, "2 4 0 0 0 0.5 1 1 1", "2 5 0 0 0 0.5 1 1 1"), "knot count");
  expect_input_error(r, replace_once(ok, "0.25 0 0 1\n", "0.25 0 nan 1\n"), "NaN");
  expect_input_error(r, replace_once(ok, "0.25 0 0 1\n", "0.25 0 0 0\n"), "zero weight");
  expect_input_error(r, ok + "garbage\n", "trailing data");
  expect_input_error(r, ok.substr(0, ok.size() - 30), "truncated");
  expect_input_error(r, replace_once(ok, "\npatches\n", "\nknotvectors\n"), "global form");
  expect_input_error(r, replace_once(ok, "edges\n20\n0 0 1\n", "edges\n20\n0 1 0\n"), "edge against its parallels");
  expect_input_error(r, replace_once(ok, "edges\n20\n0 0 1\n", "edges\n20\n0 0 7\n"), "edge not in the patch");
}

TEST(Malformed, Hdf5) {
  const std::string ok = test::slurp(seed_dir() + "two_cubes.h5");
  ASSERT_NO_THROW(read_hdf5_multipatch_image(ok, "ok"));
  const Reader r = read_hdf5_multipatch_image;
  expect_input_error(r, "", "empty");
  expect_input_error(r, "plain text, not HDF5", "text");
  for (size_t cut : {size_t(8), ok.size() / 4, ok.size() / 2, ok.size() - 100}) expect_input_error(r, ok.substr(0, cut), "truncated");
  expect_input_error(r, replace_once(ok, "hexsweep-multipatch", "hexsweep-multipatcX"), "format name");
  EXPECT_THROW(read_multipatch(test::temp_path("does-not-exist.h5")), InputError);
  EXPECT_THROW(read_multipatch(seed_dir() + "two_cubes.txt.h5"), InputError);
}

// Deterministic mini-fuzz: truncations and random byte edits of each text
// seed must parse or throw InputError, nothing else.
TEST(Malformed, RandomDamageNeverCrashes) {
  std::mt19937 rng(12345);
  const std::vector<std::pair<std::string, Reader>> formats = {
      {"two_cubes.txt", read_geopdes_txt}, {"two_cubes.xml", read_gismo_xml}, {"two_cubes.mfem", read_mfem_nurbs}};
  const std::string alphabet = "0123456789 .-+eE\n#<>/\"=naif";
  int accepted = 0, rejected = 0;
  for (const auto& [file, read] : formats) {
    const std::string ok = test::slurp(seed_dir() + file);
    for (int trial = 0; trial < 400; ++trial) {
      std::string s = ok;
      const int edits = 1 + int(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        const size_t at = rng() % s.size();
        switch (rng() % 3) {
          case 0: s[at] = alphabet[rng() % alphabet.size()]; break;
          case 1: s.erase(at, 1 + rng() % 8); break;
          default: s.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
        }
        if (s.empty()) s = "x";
      }
      try {
        read(s, "fuzz");
        ++accepted;
      } catch (const InputError&) {
        ++rejected;
      } catch (const std::exception& e) {
        ADD_FAILURE() << file << " trial " << trial << ": " << e.what();
      }
    }
  }
  EXPECT_GT(rejected, 0);
  std::cout << "random damage: " << accepted << " accepted, " << rejected << " rejected\n";
}

}  // namespace
