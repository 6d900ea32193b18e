#include "io/write_surface.h"

#include <cctype>
#include <filesystem>
#include <iomanip>
#include <ostream>

#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {

void write_surface(const std::string& path, const SurfaceMesh& m) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".off" && ext != ".obj") throw OutputError(path, "unknown surface extension '" + ext + "' (use .off or .obj)");
  write_file_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    if (ext == ".off") {
      out << "OFF\n" << m.V.rows() << ' ' << m.F.rows() << " 0\n";
      for (Eigen::Index i = 0; i < m.V.rows(); ++i) out << m.V(i, 0) << ' ' << m.V(i, 1) << ' ' << m.V(i, 2) << '\n';
      for (Eigen::Index f = 0; f < m.F.rows(); ++f) out << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
    } else {
      for (Eigen::Index i = 0; i < m.V.rows(); ++i) out << "v " << m.V(i, 0) << ' ' << m.V(i, 1) << ' ' << m.V(i, 2) << '\n';
      for (Eigen::Index f = 0; f < m.F.rows(); ++f)
        out << "f " << m.F(f, 0) + 1 << ' ' << m.F(f, 1) + 1 << ' ' << m.F(f, 2) + 1 << '\n';
    }
  });
}

}  // namespace hexsweep
