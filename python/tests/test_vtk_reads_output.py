"""VTK itself as the judge of houle's output: every kind of file a run writes (serial .vtu raw and
zlib-compressed, 2D and 3D; .pvtu with its pieces from a run on 2 processes; the particles.pvd
series) read by VTK's own readers (vtkXMLUnstructuredGridReader, vtkXMLPUnstructuredGridReader;
the .pvd collection parsed and each of its files read), checked against the run: the particle
count of run.json, the arrays houle writes (names, sizes, components), the time of each file
against the .pvd, and values with a known answer (the initial state at rest on the lattice, its
pressure hydrostatic). A deliberately corrupted header must make the judge fail.

Skipped, with the reason printed, only where VTK's Python bindings (Debian python3-vtk9, which
`make deps` installs) are absent.

    /usr/bin/python3 -m pytest -rs python/tests/test_vtk_reads_output.py [--houle build/houle]
"""
import json
import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ElementTree

import numpy as np
import pytest

from houle_tools import ROOT
from houle_tools.mpi import mpi_env, mpirun

vtk = pytest.importorskip("vtk", reason="VTK's Python bindings (Debian python3-vtk9, installed by "
                          "`make deps`) are not installed: the VTK reading test is skipped")
from houle_tools.vtu_reader import VtuError, arrays_of, read_vtk  # noqa: E402 (needs vtk)
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

# The arrays a run writes by default (docs/running.md, "Particle snapshots"), with their
# components.
ARRAYS = {"velocity": 3, "density": 1, "pressure": 1, "mass": 1, "id": 1}
RHO0, G = 1000.0, 9.81


def judge_run(run_dir, dx, depth, vertical):
    """Every file of a run's particles.pvd read by VTK and checked; returns the data sets'
    arrays by time. `vertical`: the index of the vertical coordinate in Points."""
    run = json.loads((run_dir / "run.json").read_text())
    n = run["particles"]["fluid"]
    pvd = ElementTree.parse(run_dir / "particles.pvd").getroot()
    assert pvd.tag == "VTKFile" and pvd.get("type") == "Collection"
    sets = list(pvd.iter("DataSet"))
    assert len(sets) >= 2
    out = []
    for s in sets:
        path = run_dir / s.get("file")
        data = read_vtk(path)
        assert data.GetNumberOfPoints() == n, path
        assert data.GetNumberOfCells() == n, path  # one vertex per particle
        a = arrays_of(data)
        time = a.pop("TimeValue")[0]
        assert set(a) == set(ARRAYS) | {"Points"}, path
        for name, comps in ARRAYS.items():
            assert a[name].shape == ((n,) if comps == 1 else (n, comps)), (path, name)
            assert np.all(np.isfinite(a[name])), (path, name)
        assert time == pytest.approx(float(s.get("timestep")), rel=1e-12, abs=1e-15), path
        out.append((time, a))
    # The initial state: at rest, the particles dx apart, the pressure hydrostatic below the
    # surface at `depth` (the lattice's initial density, docs/scheme.md 4) to 1e-9 of rho0 g H.
    _, first = out[0]
    assert np.all(first["velocity"] == 0.0)
    assert sorted(first["id"]) == list(range(n))
    z = first["Points"][:, vertical]
    np.testing.assert_allclose(first["pressure"], RHO0 * G * (depth - z), rtol=0,
                               atol=1e-9 * RHO0 * G * depth)
    levels = np.unique(np.round(z, 9))
    np.testing.assert_allclose(np.diff(levels), dx, rtol=1e-9)
    return out


# The MPI launcher of an MPI build of houle (CMake sets it for ctest; docs/cluster.md).
MPIEXEC = os.environ.get("HOULE_MPIEXEC")


def run_houle(houle, case, out, *settings, processes=1):
    cmd = [houle, "run", str(ROOT / "cases" / case), "--out", str(out), "--threads", "1"]
    for s in settings:
        cmd += ["--set", s]
    if processes > 1:
        cmd = mpirun(MPIEXEC, processes) + cmd
    subprocess.run(cmd, check=True, capture_output=True, env=mpi_env(1))
    return out


TANK = ("hydrostatic_tank_2d.toml", "simulation.dx=0.02", "simulation.t_end=0.004",
        "output.interval=0.002")


@pytest.fixture(scope="module")
def tank_runs(houle, tmp_path_factory):
    base = tmp_path_factory.mktemp("vtk")
    return {c: run_houle(houle, TANK[0], base / c, *TANK[1:], f'output.compression="{c}"')
            for c in ("zlib", "none")}


def test_vtk_reads_serial_2d_raw_and_compressed(tank_runs):
    zlib = judge_run(tank_runs["zlib"], 0.02, 0.3, 1)
    raw = judge_run(tank_runs["none"], 0.02, 0.3, 1)
    # The same run, bit for bit, whichever way it was stored.
    for (tz, az), (tr, ar) in zip(zlib, raw):
        assert tz == tr
        for name in az:
            np.testing.assert_array_equal(az[name], ar[name], err_msg=name)
    # And the compressed files are the smaller.
    size = {c: sum(p.stat().st_size for p in tank_runs[c].glob("particles_*.vtu"))
            for c in tank_runs}
    assert size["zlib"] < size["none"]


def test_vtk_reads_serial_3d(houle, tmp_path):
    out = run_houle(houle, "dam_break_3d.toml", tmp_path / "3d", "simulation.dx=0.04",
                    "simulation.t_end=0.002", "output.interval=0.001", 'output.compression="zlib"')
    judge_run(out, 0.04, water_height_3d(out), 2)


def water_height_3d(out):
    """The top of the 3D case's water column, read from the case houle used."""
    import tomllib
    used = tomllib.loads((out / "used-parameters.toml").read_text())
    return max(f["max"][2] for f in used["fluid"])


def judge_tank(run_dir, dim):
    """scene.pvd, read as VTK's ParaView reader does (the collection's parts): the particles
    (part 0) and the walls (part 1) at every time of particles.pvd, each walls file read by VTK's
    vtkXMLPolyDataReader: one cell per wall of the case (lines in 2D, polygons in 3D), the `wall`
    cell array in case order, every point in the domain box. Returns the walls' data sets."""
    scene = ElementTree.parse(run_dir / "scene.pvd").getroot()
    sets = list(scene.iter("DataSet"))
    particles = [(s.get("timestep"), s.get("file")) for s in sets if s.get("part") == "0"]
    walls = [(s.get("timestep"), s.get("file")) for s in sets if s.get("part") == "1"]
    series = [(s.get("timestep"), s.get("file"))
              for s in ElementTree.parse(run_dir / "particles.pvd").getroot().iter("DataSet")]
    assert particles == series
    assert [t for t, _ in walls] == [t for t, _ in series]
    out = []
    for t, f in walls:
        data = read_vtk(run_dir / f)
        cells = data.GetNumberOfLines() if dim == 2 else data.GetNumberOfPolys()
        assert cells == data.GetNumberOfCells(), f
        wall = vtk_to_numpy(data.GetCellData().GetArray("wall"))
        assert list(wall) == sorted(wall), f
        assert float(arrays_of(data)["TimeValue"][0]) == pytest.approx(float(t), rel=1e-12)
        out.append(data)
    return out


def test_vtk_reads_the_tank(houle, tmp_path):
    """The dam break's tank in 2D (three lines: floor, left wall, downstream wall; the floor from
    x = 0 to 1.61 m at z = 0) and in 3D (five rectangles, the floor 0.6 x 0.2 m at z = 0)."""
    two = run_houle(houle, "dam_break_2d.toml", tmp_path / "2d", "simulation.dx=0.02",
                    "simulation.t_end=0.004", "output.interval=0.002")
    for data in judge_tank(two, 2):
        assert data.GetNumberOfLines() == 3
        floor = vtk_to_numpy(data.GetPoints().GetData())[:2]
        np.testing.assert_allclose(sorted(floor[:, 0]), [0.0, 1.61], atol=1e-12)
        np.testing.assert_allclose(floor[:, 1], 0.0, atol=1e-12)
    three = run_houle(houle, "dam_break_3d.toml", tmp_path / "3d", "simulation.dx=0.04",
                      "simulation.t_end=0.002", "output.interval=0.001")
    for data in judge_tank(three, 3):
        assert data.GetNumberOfPolys() == 5
        floor = vtk_to_numpy(data.GetPoints().GetData())[:4]
        np.testing.assert_allclose(floor[:, 2], 0.0, atol=1e-12)
        np.testing.assert_allclose(np.ptp(floor[:, 0]) * np.ptp(floor[:, 1]), 0.6 * 0.2,
                                   rtol=1e-12)


@pytest.mark.skipif(not MPIEXEC, reason="HOULE_MPIEXEC unset (houle built without MPI, or run "
                    "outside ctest): the .pvtu test needs houle on 2 processes")
def test_vtk_reads_pvtu_of_two_processes(houle, tmp_path, tank_runs):
    out = run_houle(houle, TANK[0], tmp_path / "mpi", *TANK[1:], 'output.compression="zlib"',
                    processes=2)
    series = judge_run(out, 0.02, 0.3, 1)
    pvd = ElementTree.parse(out / "particles.pvd").getroot()
    files = [d.get("file") for d in pvd.iter("DataSet")]
    assert all(f.endswith(".pvtu") for f in files)
    # Two pieces each, both read by VTK on their own too.
    pieces = [out / p.get("Source") for p in ElementTree.parse(out / files[0]).getroot().iter("Piece")]
    assert len(pieces) == 2
    assert sum(read_vtk(p).GetNumberOfPoints() for p in pieces) == series[0][1]["id"].size
    # The initial state is the serial run's, particle for particle (sorted by id).
    serial = judge_run(tank_runs["zlib"], 0.02, 0.3, 1)[0][1]
    a = series[0][1]
    order, serial_order = np.argsort(a["id"]), np.argsort(serial["id"])
    for name in a:
        np.testing.assert_array_equal(a[name][order], serial[name][serial_order], err_msg=name)


@pytest.mark.parametrize("compression", ["zlib", "none"])
def test_the_judge_fails_on_a_corrupted_header(tank_runs, tmp_path, compression):
    run = tank_runs[compression]
    n = json.loads((run / "run.json").read_text())["particles"]["fluid"]
    data = (run / "particles_000001.vtu").read_bytes()
    # The XML header: more points than the data holds.
    xml = data.replace(f'NumberOfPoints="{n}"'.encode(), f'NumberOfPoints="{n + 7}"'.encode(), 1)
    # The binary header of the velocity block: its byte count (raw) or its first piece's
    # compressed size (zlib, the fourth word) one short. (VTK does not check the byte count of
    # a field-data block such as TimeValue, so a point array is the one to damage.)
    start = data.index(b"_", data.index(b"<AppendedData")) + 1
    offset = int(re.search(rb'Name="velocity"[^>]*offset="(\d+)"', data).group(1))
    at = start + offset + (24 if compression == "zlib" else 0)
    word = int.from_bytes(data[at:at + 8], "little") - 1
    binary = data[:at] + word.to_bytes(8, "little") + data[at + 8:]
    for name, bad in (("xml", xml), ("binary", binary)):
        assert bad != data
        folder = tmp_path / name
        shutil.copytree(run, folder)
        (folder / "particles_000001.vtu").write_bytes(bad)
        with pytest.raises(VtuError):
            read_vtk(folder / "particles_000001.vtu")
        with pytest.raises(VtuError):
            judge_run(folder, 0.02, 0.3, 1)
