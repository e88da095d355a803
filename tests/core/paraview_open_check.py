#!/usr/bin/env pvpython
"""Opens the XDMF output of core/xdmf.cpp with ParaView and checks what ParaView sees.

Not run by ctest: ParaView is not a project dependency. Run it by hand after building test_xdmf:

    pvpython --force-offscreen-rendering tests/core/paraview_open_check.py build/tests/core/test_xdmf

The test program's ParaViewSample test writes fields.h5/.xmf and particles.h5/.xmf into a
temporary folder (MLF_XDMF_SAMPLE_DIR); this script then opens both files with ParaView's XDMF
readers (legacy "XDMF Reader", "Xdmf3ReaderS", and whatever OpenDataFile picks) and compares every
step's geometry and arrays with the values that test wrote (formulas repeated below). Exit status
0 when every check passes (the sample folder is then removed; on failure it is kept).
"""
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import paraview
from paraview import simple
from vtk.numpy_interface import dataset_adapter as dsa

# The sample of tests/core/test_xdmf.cpp (XdmfTest.ParaViewSample).
X_NODES = [0.0, 0.1, 0.3, 0.6, 1.0]
Y_NODES = [0.0, 0.2, 0.4, 0.6]
Z_NODES = [-0.05, 0.0, 0.05]
NX, NY, NZ = len(X_NODES) - 1, len(Y_NODES) - 1, len(Z_NODES) - 1
CELLS = NX * NY * NZ
COUNTS = [3, 5, 0, 2]
TIMES = [0.25 * s for s in range(len(COUNTS))]

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL", what)


def leaf(data):
    """The first non-composite dataset (the Xdmf3 readers may wrap it in a multiblock)."""
    if data.IsA("vtkCompositeDataSet"):
        it = data.NewIterator()
        it.InitTraversal()
        return it.GetCurrentDataObject() if not it.IsDoneWithTraversal() else None
    return data


def output_of(reader, t):
    """The reader's output at time t. In pvpython's builtin session the client-side object is the
    reader itself; servermanager.Fetch() is not used because in the Debian 5.11.0 build it returns
    a vtkRectilinearGrid with every coordinate array replaced by the x array and half of each cell
    array zeroed, while the reader's own output (and SaveData) is correct."""
    reader.UpdatePipeline(t)
    return leaf(reader.GetClientSideObject().GetOutputDataObject(0))


def open_with(kind, path):
    if kind == "XDMFReader":
        return simple.XDMFReader(FileNames=[path])
    if kind == "Xdmf3ReaderS":
        return simple.Xdmf3ReaderS(FileName=[path])
    return simple.OpenDataFile(path)


def check_fields(kind, path):
    reader = open_with(kind, path)
    label = f"{kind} fields"
    print(f"{kind} opens {os.path.basename(path)} with the reader '{reader.GetXMLName()}'")
    check(np.allclose(list(reader.TimestepValues), TIMES, rtol=0, atol=0), f"{label}: times {list(reader.TimestepValues)}")
    for s, t in enumerate(TIMES):
        d = output_of(reader, t)
        where = f"{label} t={t}"
        check(d is not None and d.GetNumberOfCells() == CELLS, f"{where}: {d.GetNumberOfCells()} cells, {CELLS} written")
        check(d.GetNumberOfPoints() == (NX + 1) * (NY + 1) * (NZ + 1), f"{where}: point count")
        check(np.allclose(d.GetBounds(), [X_NODES[0], X_NODES[-1], Y_NODES[0], Y_NODES[-1], Z_NODES[0], Z_NODES[-1]],
                          rtol=0, atol=0), f"{where}: bounds {d.GetBounds()}")
        cd = dsa.WrapDataObject(d).CellData
        expected_phi = 0.125 + np.arange(CELLS) / 64.0 + s
        phi = np.asarray(cd["phi_s"])
        check(phi.shape == (CELLS,) and np.array_equal(phi, expected_phi), f"{where}: phi_s values")
        lo, hi = d.GetCellData().GetArray("phi_s").GetRange()
        check((lo, hi) == (expected_phi.min(), expected_phi.max()), f"{where}: phi_s range {(lo, hi)}")
        u = np.asarray(cd["u"])
        expected_u = np.stack([np.arange(CELLS), -np.arange(CELLS), np.full(CELLS, s)], axis=1).astype(float)
        check(u.shape == (CELLS, 3) and np.array_equal(u, expected_u), f"{where}: u values")
        # C order [z][y][x]: cell c = (k*NY + j)*NX + i must sit at x in [X_i, X_i+1] etc.
        for c in (0, 7, CELLS - 1):
            k, j, i = c // (NX * NY), (c // NX) % NY, c % NX
            b = d.GetCell(c).GetBounds()
            check(b == (X_NODES[i], X_NODES[i + 1], Y_NODES[j], Y_NODES[j + 1], Z_NODES[k], Z_NODES[k + 1]),
                  f"{where}: cell {c} bounds {b}")
    simple.Delete(reader)


def check_particles(kind, path):
    reader = open_with(kind, path)
    label = f"{kind} particles"
    check(np.allclose(list(reader.TimestepValues), TIMES, rtol=0, atol=0), f"{label}: times")
    for s, t in enumerate(TIMES):
        d = output_of(reader, t)
        n = COUNTS[s]
        where = f"{label} t={t}"
        got = 0 if d is None else d.GetNumberOfPoints()
        check(got == n, f"{where}: {got} particles, {n} written")
        if n == 0 or got != n:
            continue
        i = np.arange(n)
        w = dsa.WrapDataObject(d)
        expected_x = np.stack([0.1 * i, np.full(n, 0.2), np.full(n, 0.01 * s)], axis=1)
        check(np.array_equal(np.asarray(w.Points), expected_x), f"{where}: positions")
        check(np.array_equal(np.asarray(w.PointData["radius"]), 1e-3 * (i + 1)), f"{where}: radius")
        expected_v = np.stack([i.astype(float), np.zeros(n), np.full(n, -float(s))], axis=1)
        check(np.array_equal(np.asarray(w.PointData["velocity"]), expected_v), f"{where}: velocity")
        check(np.array_equal(np.asarray(w.PointData["id"]), 10 * s + i), f"{where}: id")
        check(np.array_equal(np.asarray(w.PointData["species"]), i % 2), f"{where}: species")
    simple.Delete(reader)


def main():
    exe = sys.argv[1] if len(sys.argv) > 1 else "build/tests/core/test_xdmf"
    out = tempfile.mkdtemp(prefix="mlf_paraview_")
    env = dict(os.environ, MLF_XDMF_SAMPLE_DIR=out)
    subprocess.run([exe, "--gtest_filter=XdmfTest.ParaViewSample"], env=env, check=True, stdout=subprocess.DEVNULL)
    print(f"ParaView {paraview.__version__ if hasattr(paraview, '__version__') else simple.GetParaViewVersion()}, "
          f"sample in {out}")
    for kind in ("XDMFReader", "Xdmf3ReaderS", "OpenDataFile"):
        check_fields(kind, os.path.join(out, "fields.xmf"))
        check_particles(kind, os.path.join(out, "particles.xmf"))
    print("ParaView open check:", "PASSED" if not failures else f"FAILED ({len(failures)} checks), files kept in {out}")
    if not failures:
        shutil.rmtree(out)
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
