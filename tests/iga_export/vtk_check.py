# Reads a Bezier .vtu with VTK (python3-vtk9) and prints what VTK sees:
# "N cells points", "T type" per distinct cell type, "X xmin xmax ymin ymax zmin zmax",
# and for every cell "C cell patch x y z" at each parametric point given on the
# command line (triples), evaluated by VTK's own rational Bezier hexahedron.
import sys
import vtk

path = sys.argv[1]
pc = [float(v) for v in sys.argv[2:]]
pcoords = [pc[i:i + 3] for i in range(0, len(pc), 3)]
r = vtk.vtkXMLUnstructuredGridReader()
r.SetFileName(path)
r.Update()
g = r.GetOutput()
print("N", g.GetNumberOfCells(), g.GetNumberOfPoints())
types = sorted(set(g.GetCellType(i) for i in range(g.GetNumberOfCells())))
for t in types:
    print("T", t)
print("X", *["%.17g" % b for b in g.GetBounds()])
patch = g.GetCellData().GetArray("PatchId")
cell = vtk.vtkGenericCell()
for i in range(g.GetNumberOfCells()):
    g.GetCell(i, cell)
    w = [0.0] * cell.GetNumberOfPoints()
    for p in pcoords:
        x = [0.0, 0.0, 0.0]
        cell.EvaluateLocation(vtk.reference(0), p, x, w)
        print("C", i, int(patch.GetValue(i)), "%.17g %.17g %.17g" % tuple(x))
