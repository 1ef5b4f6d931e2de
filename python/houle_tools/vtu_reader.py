"""Reads the particle snapshots houle writes into numpy arrays, by array name, with VTK's own
readers (Debian python3-vtk9): a .vtu (src/io/vtu_writer.cpp: VTK XML UnstructuredGrid,
appended data, raw or zlib-compressed) or a .pvtu of a run on several processes
(src/io/pvtu_writer.cpp), whose .vtu pieces, one per process, are read and joined in the order
the .pvtu names them; the .pvtu and .pvd collections are parsed by the standard library's XML
parser. Shared by the validation drivers, houle_tools.mpi_compare and the benchmarks; run them
with /usr/bin/python3 (numpy, vtk)."""
import os
import xml.etree.ElementTree as ElementTree

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


class VtuError(ValueError):
    """A file VTK's reader refused, with VTK's messages."""


def read_vtk(path):
    """The data set VTK's reader makes of `path` (.vtu, .pvtu with its pieces, or the .vtp of a
    run's walls). Raises
    VtuError with VTK's messages where the reader reports any error or warning: VTK itself
    returns an empty data set for a file it cannot read."""
    log = vtk.vtkStringOutputWindow()
    previous = vtk.vtkOutputWindow.GetInstance()
    vtk.vtkOutputWindow.SetInstance(log)
    try:
        reader = (vtk.vtkXMLPUnstructuredGridReader() if str(path).endswith(".pvtu")
                  else vtk.vtkXMLPolyDataReader() if str(path).endswith(".vtp")
                  else vtk.vtkXMLUnstructuredGridReader())
        reader.SetFileName(str(path))
        reader.Update()
        messages = log.GetOutput().strip()
        if reader.GetErrorCode() != 0 or "ERROR" in messages or "Warning" in messages:
            raise VtuError(f"{path}: {messages or 'VTK error code %d' % reader.GetErrorCode()}")
        return reader.GetOutput()
    finally:
        vtk.vtkOutputWindow.SetInstance(previous)


def arrays_of(data):
    """{name: array} of a VTK data set: "Points" (n, 3), every point array (several components:
    shape (n, components)) and "TimeValue" (one value) where the field data has it."""
    n = data.GetNumberOfPoints()
    points = data.GetPoints()
    out = {"Points": vtk_to_numpy(points.GetData()) if points is not None and n > 0
           else np.zeros((0, 3))}
    pd = data.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(k)
        values = vtk_to_numpy(a)
        comps = a.GetNumberOfComponents()
        out[pd.GetArrayName(k)] = values.reshape(-1, comps) if comps > 1 else values.reshape(-1)
    time = data.GetFieldData().GetArray("TimeValue")
    if time is not None:
        out["TimeValue"] = vtk_to_numpy(time).reshape(-1)
    return out


def read_piece(path):
    """{name: array} of one .vtu (arrays_of)."""
    return arrays_of(read_vtk(path))


def _root(path, kind):
    try:
        return ElementTree.parse(str(path)).getroot()
    except ElementTree.ParseError as e:  # a .vtu given by mistake holds binary data
        raise ValueError(f"{path}: not a {kind} ({e})") from e


def pvtu_pieces(path):
    """The piece files a .pvtu names, as paths (relative to the .pvtu's folder)."""
    root = _root(path, ".pvtu")
    if root.tag != "VTKFile" or root.get("type") != "PUnstructuredGrid":
        raise ValueError(f"{path}: not a .pvtu")
    folder = os.path.dirname(str(path))
    return [os.path.join(folder, p.get("Source")) for p in root.iter("Piece")]


def read_vtu(path):
    """{name: array} of a snapshot, .vtu or .pvtu (its pieces joined in the .pvtu's order);
    arrays of several components have shape (n, components)."""
    if not str(path).endswith(".pvtu"):
        return read_piece(path)
    pieces = [read_piece(p) for p in pvtu_pieces(path)]
    names = list(pieces[0])
    for k, p in enumerate(pieces):
        if list(p) != names:
            raise ValueError(f"{path}: piece {k} holds {list(p)}, piece 0 {names}")
    # TimeValue is one value per piece (the same): keep one.
    return {n: pieces[0][n] if n == "TimeValue" else np.concatenate([p[n] for p in pieces])
            for n in names}


def snapshots(run_dir):
    """[(time, path)] of a run's particles.pvd, in file order."""
    root = _root(os.path.join(run_dir, "particles.pvd"), ".pvd")
    return [(float(d.get("timestep")), os.path.join(run_dir, d.get("file")))
            for d in root.iter("DataSet")]
