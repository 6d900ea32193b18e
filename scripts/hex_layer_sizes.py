#!/usr/bin/python3
"""Per-layer cell sizes of a hexsweep hex.vtu (needs python3-vtk9).

  scripts/hex_layer_sizes.py OUT/hex.vtu FIRST LAST [SELECT]

For every sweep layer FIRST..LAST-1 (cell array `layer`) prints the hexes in
it, their mean in-slice edge lengths (hex edges 0-1 and 1-2), the mean layer
thickness (edge 0-4), the extent of the layer and its minimum scaled Jacobian.
SELECT is a numpy expression on `cen` (hex centroids, N x 3) that restricts the
hexes, e.g. "cen[:,0] > -1.5" for one of the bunny's ears. Layers much thicker
than their cells are wide next to a tip are where sweeps fold
(docs/hexmesh.md, "Layers by arc length").
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy as v2n

if len(sys.argv) < 4:
    sys.exit(__doc__)
reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
grid = reader.GetOutput()
if grid.GetNumberOfCells() == 0:
    sys.exit(f"{sys.argv[1]}: no hexes read")
cells = grid.GetCellData()
layer = v2n(cells.GetArray("layer"))
sj = v2n(cells.GetArray("scaled_jacobian"))
P = v2n(grid.GetPoints().GetData())
C = v2n(grid.GetCells().GetConnectivityArray()).reshape(-1, 8)
cen = P[C].mean(axis=1)
select = eval(sys.argv[4], {"np": np}, {"cen": cen}) if len(sys.argv) > 4 else np.ones(len(C), bool)
for L in range(int(sys.argv[2]), int(sys.argv[3])):
    s = np.where((layer == L) & select)[0]
    if len(s) == 0:
        continue
    e01 = np.linalg.norm(P[C[s, 1]] - P[C[s, 0]], axis=1).mean()
    e12 = np.linalg.norm(P[C[s, 2]] - P[C[s, 1]], axis=1).mean()
    e04 = np.linalg.norm(P[C[s, 4]] - P[C[s, 0]], axis=1).mean()
    pts = P[C[s]].reshape(-1, 3)
    extent = pts.max(axis=0) - pts.min(axis=0)
    print(f"layer {L}: {len(s)} hexes, in-slice {e01:.4g} {e12:.4g}, thickness {e04:.4g}, "
          f"extent {np.array2string(extent, precision=3)}, min SJ {sj[s].min():.3f}")
