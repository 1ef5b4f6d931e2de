"""Tests of houle_tools/vtu_reader.py on the snapshots houle writes: a short run of the still
tank read back, the particle count that run.json gives, the snapshots of particles.pvd in time
order, the fields with their shapes and the initial state (at rest, the lattice spacing dx).

    /usr/bin/python3 -m pytest python/tests/test_vtu_reader.py [--houle build/houle]
"""
import json
import subprocess

import numpy as np
import pytest

from houle_tools import ROOT
from houle_tools.vtu_reader import pvtu_pieces, read_vtu, snapshots


@pytest.fixture(scope="module")
def run_dir(houle, tmp_path_factory):
    out = tmp_path_factory.mktemp("tank")
    subprocess.run([houle, "run", str(ROOT / "cases" / "hydrostatic_tank_2d.toml"), "--out", str(out),
                    "--threads", "1", "--set", "simulation.dx=0.02", "--set", "simulation.t_end=0.004",
                    "--set", "output.interval=0.002"], check=True, capture_output=True)
    return out


def test_snapshots_and_fields(run_dir):
    snaps = snapshots(run_dir)
    assert [t for t, _ in snaps] == pytest.approx([0.0, 0.002, 0.004], abs=1e-12)
    n = json.loads((run_dir / "run.json").read_text())["particles"]["fluid"]
    for _, path in snaps:
        d = read_vtu(path)
        assert d["Points"].shape == (n, 3)
        assert d["velocity"].shape == (n, 3)
        assert d["pressure"].shape == (n,) and d["density"].shape == (n,)
    first = read_vtu(snaps[0][1])
    assert np.all(first["velocity"] == 0.0)  # the initial state is at rest
    xs = np.unique(np.round(first["Points"][:, 0], 9))
    assert np.allclose(np.diff(xs), 0.02)  # the lattice: dx apart (exact to 1e-9 after rounding)


def test_a_vtu_is_not_a_pvtu(run_dir):
    with pytest.raises(ValueError, match="not a .pvtu"):
        pvtu_pieces(snapshots(run_dir)[0][1])
