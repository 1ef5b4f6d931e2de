"""The readings of houle_tools.validation.dam_break_impact on synthetic runs whose answer is known:
the arrival (the first time the raw 3 mm probe reads 0.05 rho g H), the first-impact peak of each
filtered probe between the arrival and t sqrt(g/H) = 3.6 (a later, larger peak is not the first
impact), the quasi-steady means of the raw and filtered 3 mm probe, and the ratios of the table.

    /usr/bin/python3 -m pytest python/tests/test_dam_break_impact.py
"""
import json
import math

import numpy as np
import pytest

from houle_tools.validation.dam_break_impact import (G, H, PROBES, QUASI_STEADY, RHO0, analyse,
                                                      table)

SCALE = RHO0 * G * H
T_STAR = math.sqrt(H / G)  # seconds per unit of t sqrt(g/H)


def write_run(folder, peak, arrival=2.4, steady=1.2, late=99.0):
    """A run folder with probes.csv (every probe: 0 before `arrival`, then a triangle of height
    `peak` rho g H 0.2 wide, then `steady`, and a `late` spike at t sqrt(g/H) = 4.5) and run.json."""
    folder.mkdir()
    ts = np.arange(0.0, 4.6, 0.01)
    cols = {"time": ts * T_STAR}
    for k, p in enumerate(PROBES):
        height = peak * (1.0 - 0.1 * k)
        v = np.where(ts < arrival, 0.0, steady)
        tri = (ts >= arrival) & (ts <= arrival + 0.2)
        v = np.where(tri, height * (1.0 - np.abs(ts - arrival - 0.1) / 0.1), v)
        v = np.where(np.isclose(ts, 4.5), late, v)
        cols[p] = v * SCALE
        cols[p + "_filtered"] = v * SCALE * 0.9
    names = list(cols)
    lines = [",".join(names)] + [",".join(repr(float(cols[n][i])) for n in names)
                                 for i in range(len(ts))]
    (folder / "probes.csv").write_text("\n".join(lines) + "\n")
    (folder / "run.json").write_text(json.dumps({
        "energy": {"creates_energy": False, "scheme_change": -1.0, "scheme_change_max": 0.0,
                   "allowance": 0.1},
        "wall_crossings": {"total": 7}, "particles": {"fluid": 100}, "steps": 10,
        "wall_time": 1.0}))
    return folder


def test_arrival_first_impact_peaks_and_quasi_steady(tmp_path):
    a = analyse(write_run(tmp_path / "run", peak=10.0))
    # The triangle starts at 0 at t* = 2.4; the first sample above 0.05 is one step later.
    assert a["arrival"] == pytest.approx(2.41, abs=1e-9)
    for k, p in enumerate(PROBES):  # the late spike at t* = 4.5 is not the first impact
        assert a["peaks_filtered"][p] == pytest.approx(0.9 * 10.0 * (1.0 - 0.1 * k), rel=1e-9)
    assert a["peak_raw_3mm"] == pytest.approx(10.0, rel=1e-9)
    assert QUASI_STEADY[1] < 4.5
    assert a["quasi_steady_raw_3mm"] == pytest.approx(1.2, rel=1e-9)
    assert a["quasi_steady_filtered_3mm"] == pytest.approx(1.08, rel=1e-9)
    assert a["wall_crossings"] == 7 and a["creates_energy"] is False


def test_a_dry_wall_has_no_arrival_and_no_peak(tmp_path):
    a = analyse(write_run(tmp_path / "dry", peak=0.0, arrival=99.0, steady=0.0, late=0.0))
    assert math.isnan(a["arrival"])
    assert all(math.isnan(v) for v in a["peaks_filtered"].values())


def test_table_ratios(tmp_path):
    rows = []
    for dx, c, peak in ((0.0075, 14.14, 10.0), (0.0075, 28.28, 15.0), (0.005, 14.14, 12.0),
                        (0.005, 28.28, 18.0)):
        run = write_run(tmp_path / f"r{dx}_{c}", peak=peak)
        rows.append({"dx": dx, "c0_factor": c, "analysis": analyse(run)})
    text = table(rows, [])
    assert "| dx 0.0075: c0 x 2.00 | 1.500 | 1.500 | 1.500 | 1.500 |" in text
    assert "| c0 14.14: H/dx 40 -> 60 | 1.200 | 1.200 | 1.200 | 1.200 |" in text
