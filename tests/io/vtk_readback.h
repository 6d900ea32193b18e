#pragma once
// Test helper: reads a VTK XML file back with python3-vtk9 (VTK's own reader,
// the one ParaView uses) and returns a short summary, so tests check our files
// against an independent consumer rather than against our own reader.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

namespace hexsweep::test {

// The Debian interpreter has python3-vtk9; a pyenv python3 earlier on PATH may not.
inline std::string vtk_python() {
  for (const char* py : {"/usr/bin/python3", "python3"}) {
    const std::string cmd = std::string(py) + " -c 'import vtk' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

inline std::string run_capture(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  return out;
}

// Summary lines printed by VTK's reader:
//   points N / cells N / types t0 t1 ... (sorted unique) / bounds xmin xmax ymin ymax zmin zmax
//   pointarray NAME NCOMP VTKTYPE MIN MAX  (one per array; range of component 0)
//   cellarray  NAME NCOMP VTKTYPE MIN MAX
//   volume V   (sum of |cell volume| for tets/hexes via vtkMeshQuality, vtu only)
//   error ...  when the reader reported an error
inline std::string vtk_summary(const std::string& python, const std::string& path) {
  const std::string script = R"PY(
import sys, vtk
p = sys.argv[1]
obs = vtk.vtkFileOutputWindow(); obs.SetFileName('/dev/null')
err = []
class Catch:
    def __call__(self, o, e): err.append(e)
r = vtk.vtkXMLUnstructuredGridReader() if p.endswith('.vtu') else vtk.vtkXMLPolyDataReader()
r.AddObserver('ErrorEvent', Catch())
r.GetExecutive().AddObserver('ErrorEvent', Catch())
r.SetFileName(p); r.Update()
d = r.GetOutput()
if err or d is None: print('error', err); sys.exit(0)
print('points', d.GetNumberOfPoints())
print('cells', d.GetNumberOfCells())
print('types', *sorted(set(d.GetCellType(i) for i in range(d.GetNumberOfCells()))))
print('bounds', *['%.17g' % b for b in d.GetBounds()])
for kind, data in (('pointarray', d.GetPointData()), ('cellarray', d.GetCellData())):
    for i in range(data.GetNumberOfArrays()):
        a = data.GetArray(i)
        lo, hi = a.GetRange(0)
        print(kind, a.GetName(), a.GetNumberOfComponents(), a.GetDataTypeAsString(), '%.17g' % lo, '%.17g' % hi)
if p.endswith('.vtu'):
    tot = 0.0
    for i in range(d.GetNumberOfCells()):
        c = d.GetCell(i)
        t = d.GetCellType(i)
        if t == 10: tot += abs(vtk.vtkMeshQuality.TetVolume(c))
        elif t == 12: tot += abs(vtk.vtkMeshQuality.HexVolume(c))
    print('volume', '%.17g' % tot)
)PY";
  std::ostringstream cmd;
  cmd << python << " -c \"$(cat <<'HEXSWEEP_EOF'\n" << script << "\nHEXSWEEP_EOF\n)\" '" << path << "' 2>&1";
  return run_capture(cmd.str());
}

// Value of the first line starting with `key ` (the rest of the line), or "".
inline std::string summary_line(const std::string& summary, const std::string& key) {
  std::istringstream in(summary);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + " ", 0) == 0) return line.substr(key.size() + 1);
  return "";
}

}  // namespace hexsweep::test
