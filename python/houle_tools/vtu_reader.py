"""Reads the particle snapshots houle writes into numpy arrays, by array name: a .vtu
(src/io/vtu_writer.cpp: VTK XML UnstructuredGrid, raw appended data, UInt64 block headers), or
a .pvtu of a run on several processes (src/io/pvtu_writer.cpp), whose .vtu pieces, one per
process, are read and joined in the order the .pvtu names them. Shared by the validation
drivers, houle_tools.mpi_compare and the benchmarks; run them with /usr/bin/python3 (numpy)."""
import os
import re

import numpy as np

_TYPES = {"Float64": np.float64, "Float32": np.float32, "Int32": np.int32, "UInt32": np.uint32,
          "Int64": np.int64, "UInt8": np.uint8}


def _attributes(tag):
    return dict(re.findall(r'(\w+)="([^"]*)"', tag))


def read_piece(path):
    """{name: array} of one .vtu; arrays of several components have shape (n, components)."""
    data = open(path, "rb").read()
    start = data.index(b"<AppendedData")
    underscore = data.index(b"_", data.index(b">", start)) + 1
    arrays = {}
    for m in re.finditer(rb"<DataArray ([^>]*)/?>", data[:start]):
        attrs = _attributes(m.group(1).decode())
        if "offset" not in attrs:
            continue
        at = underscore + int(attrs["offset"])
        nbytes = int(np.frombuffer(data, np.uint64, 1, at)[0])
        dtype = np.dtype(_TYPES[attrs["type"]])
        a = np.frombuffer(data, dtype, nbytes // dtype.itemsize, at + 8)
        comps = int(attrs.get("NumberOfComponents", "1"))
        arrays[attrs.get("Name", "")] = a.reshape(-1, comps) if comps > 1 else a
    return arrays


def pvtu_pieces(path):
    """The piece files a .pvtu names, as paths (relative to the .pvtu's folder)."""
    data = open(path, "rb").read()  # bytes: a .vtu given by mistake holds binary data
    if b'type="PUnstructuredGrid"' not in data:
        raise ValueError(f"{path}: not a .pvtu")
    text = data.decode()
    folder = os.path.dirname(str(path))
    return [os.path.join(folder, _attributes(m.group(1))["Source"])
            for m in re.finditer(r"<Piece ([^>]*)/?>", text)]


def read_vtu(path):
    """{name: array} of a snapshot, .vtu or .pvtu (its pieces joined); arrays of several
    components have shape (n, components)."""
    if not str(path).endswith(".pvtu"):
        return read_piece(path)
    pieces = [read_piece(p) for p in pvtu_pieces(path)]
    names = list(pieces[0])
    for k, p in enumerate(pieces):
        if list(p) != names:
            raise ValueError(f"{path}: piece {k} holds {list(p)}, piece 0 {names}")
    # TimeValue is one value per piece (the same): keep one. The cell arrays of the pieces
    # number each piece's vertices from 0, so joined they would mean nothing: left out.
    return {n: pieces[0][n] if n == "TimeValue" else np.concatenate([p[n] for p in pieces])
            for n in names if n not in ("connectivity", "offsets", "types")}


def snapshots(run_dir):
    """[(time, path)] of a run's particles.pvd, in file order."""
    pvd = open(os.path.join(run_dir, "particles.pvd")).read()
    return [(float(t), os.path.join(run_dir, f))
            for t, f in re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', pvd)]
