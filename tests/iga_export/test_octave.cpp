// Cross-checks with the Octave NURBS toolbox (octave-nurbs), the library
// GeoPDEs builds on; needs no code of ours on the Octave side except a short
// file reader (read_geopdes.m; the toolbox writes these files but cannot read).
// (a) nrbexport files of nrbmak patches, read by us, evaluate to nrbeval's values;
// (b) our files, read in Octave, evaluate with nrbeval to our values, and
//     nrbmultipatch finds exactly the interfaces we wrote.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "iga_export/geopdes_txt.h"
#include "iga_export/multipatch_io.h"
#include "spline/spline_eval.h"
#include "iga_test_shapes.h"

using namespace hexsweep;

namespace {

const double grid[] = {0.0, 0.17, 0.5, 0.83, 1.0};

bool have_octave_nurbs() {
  static const int ok = test::run_command("octave --no-gui --eval \"pkg load nurbs\" >/dev/null 2>&1");
  return ok == 0;
}

// Runs Octave code; the code writes its results to `out_file`.
void run_octave(const std::string& code, const std::string& out_file) {
  std::remove(out_file.c_str());
  const std::string script = out_file + ".m";  // one script per test: ctest may run them in parallel
  {
    std::ofstream s(script);
    s << "addpath('" << HEXSWEEP_SOURCE_DIR << "/tests/iga_export');\npkg load nurbs;\n"
      << "warning('off', 'all');\n" << code << "\n";
  }
  std::string log;
  test::run_command("octave --no-gui --quiet --no-window-system '" + script + "' 2>&1", &log);
  ASSERT_FALSE(test::slurp(out_file).empty()) << "Octave produced no output:\n" << log;
}

// Octave code that writes "P patch a b c x y z" lines of nrbeval at the
// normalized grid points into file `f` for the struct array `nrb`.
std::string octave_eval_code(const std::string& f) {
  return "t = [0 0.17 0.5 0.83 1];\n"
         "fid = fopen('" + f + "', 'w');\n"
         "for p = 1:numel(nrb)\n"
         "  uvw = cell(1,3);\n"
         "  for d = 1:3; k = nrb(p).knots{d}; uvw{d} = k(1) + t * (k(end) - k(1)); end\n"
         "  x = nrbeval(nrb(p), uvw);\n"
         "  for a = 1:5; for b = 1:5; for c = 1:5\n"
         "    fprintf(fid, 'P %d %d %d %d %.17g %.17g %.17g\\n', p-1, a-1, b-1, c-1, x(1,a,b,c), x(2,a,b,c), x(3,a,b,c));\n"
         "  end; end; end\n"
         "end\n";
}

// Compares "P ..." lines with our evaluation; returns the number of points.
int compare_points(const Multipatch& mp, const std::string& text, double tol) {
  std::istringstream in(text);
  std::string tag;
  int count = 0;
  double worst = 0;
  while (in >> tag) {
    if (tag != "P") {
      std::string rest;
      std::getline(in, rest);
      continue;
    }
    int p, a, b, c;
    Vec3 x;
    in >> p >> a >> b >> c >> x[0] >> x[1] >> x[2];
    EXPECT_LT(p, int(mp.patches.size()));
    if (p >= int(mp.patches.size())) return count;
    const Vec3 ours = evaluate(mp.patches[size_t(p)], domain_point(mp.patches[size_t(p)], Vec3(grid[a], grid[b], grid[c])));
    worst = std::max(worst, (ours - x).norm());
    ++count;
  }
  EXPECT_LE(worst, tol);
  return count;
}

TEST(Octave, NrbexportFilesReadAndEvaluateLikeNrbeval) {
  if (!have_octave_nurbs()) GTEST_SKIP() << "octave with the nurbs package not installed";
  const std::string geo = test::temp_path("octave_export.txt"), pts = test::temp_path("octave_points_a.txt");
  run_octave("nrb = make_octave_patches();\nnrbexport(nrb, [], [], '" + geo + "');\n" + octave_eval_code(pts), pts);
  const Multipatch mp = read_multipatch(geo);
  ASSERT_EQ(mp.patches.size(), 2u);
  EXPECT_TRUE(mp.patches[0].rational());
  EXPECT_EQ(mp.patches[0].basis[0].degree, 2);
  EXPECT_EQ(mp.patches[1].basis[1].degree, 3);
  EXPECT_EQ(compare_points(mp, test::slurp(pts), 1e-10), 2 * 125);
}

TEST(Octave, OurFilesEvaluateLikeOursAndNrbmultipatchAgrees) {
  if (!have_octave_nurbs()) GTEST_SKIP() << "octave with the nurbs package not installed";
  const Multipatch mp = test::ogrid_cylinder(true);
  const std::string geo = test::temp_path("ours_for_octave.txt"), pts = test::temp_path("octave_points_b.txt");
  write_multipatch(geo, mp);
  run_octave("nrb = read_geopdes('" + geo + "');\n" + octave_eval_code(pts) +
                 "[intf, bnd] = nrbmultipatch(nrb);\n"
                 "for i = 1:numel(intf)\n"
                 "  fprintf(fid, 'I %d %d %d %d %d %d %d\\n', intf(i).patch1, intf(i).side1, intf(i).patch2, intf(i).side2, "
                 "intf(i).flag, intf(i).ornt1, intf(i).ornt2);\n"
                 "end\n"
                 "fprintf(fid, 'B %d\\n', numel(bnd));\nfclose(fid);\n",
             pts);
  const std::string text = test::slurp(pts);
  EXPECT_EQ(compare_points(mp, text, 1e-10), 5 * 125);
  std::vector<PatchInterface> found;
  std::istringstream in(text);
  std::string line;
  int boundary = -1;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string tag;
    l >> tag;
    if (tag == "I") {
      int p1, s1, p2, s2, f, o1, o2;
      l >> p1 >> s1 >> p2 >> s2 >> f >> o1 >> o2;
      found.push_back(interface_from_geopdes(p1 - 1, s1 - 1, p2 - 1, s2 - 1, f, o1, o2));
    } else if (tag == "B") {
      l >> boundary;
    }
  }
  EXPECT_EQ(test::canonical_set(found), test::canonical_set(mp.interfaces));
  EXPECT_EQ(boundary, int(mp.boundary.size()));
}

}  // namespace
