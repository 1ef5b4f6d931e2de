"""Tests of houle_tools/wave_theory.py, the independent check of the C++ wave theory: each root
satisfies its relation, the figures agree with those the C++ (src/waves/) wrote into the
wave-analysis.json and solitary-analysis.json of results/, and the linear wavelengths with the
seed's Figure 2 (scheme.md 5).

    /usr/bin/python3 -m pytest python/tests/test_wave_theory.py
"""
import json
import math

import pytest

from houle_tools import ROOT
from houle_tools import wave_theory as w

FREQS = [0.2, 0.5, 1.0, 1.25, 1.5, 2.0, 3.0]  # Hz
DEPTHS = [0.05, 0.305, 1.0]  # m: k h from 0.09 to 36


def stokes3_residual(k, omega, h, a):
    s = math.sinh(k * h)
    return w.G * k * math.tanh(k * h) * (1 + (k * a) ** 2 * (1 + 1 / s**2 + 9 / (8 * s**4))) / omega**2 - 1


def test_linear_root_satisfies_the_dispersion_relation():
    worst = max(abs(w.G * k * math.tanh(k * h) / (2 * math.pi * f) ** 2 - 1)
                for f in FREQS for h in DEPTHS for k in [w.linear_k(2 * math.pi * f, h)])
    assert worst < 1e-13  # measured 3.3e-16 (1.5 ulp), allowed 1e-13


def test_stokes3_root_satisfies_the_third_order_relation():
    worst = max(abs(stokes3_residual(2 * math.pi / w.stokes3_L(1 / f, h, a), 2 * math.pi * f, h, a))
                for f in FREQS for h in DEPTHS for a in (0.001, 0.01) if a <= 0.1 * h)
    assert worst < 1e-13  # measured 4.4e-16, allowed 1e-13


def test_stokes3_tends_to_linear_for_small_amplitude():
    ratio = w.stokes3_L(0.8, 0.305, 1e-9) / w.linear_wavelength(0.8, 0.305)
    assert abs(ratio - 1) < 1e-12  # measured 0 (a correction of (k a)^2 ~ 1e-16), allowed 1e-12


def test_group_velocity_limits():
    # Deep water (k h = 80): c_g = c / 2; shallow water (k h = 0.0063): c_g = c (1 - (k h)^2 / 3).
    k = w.linear_k(2 * math.pi * 2.0, 5.0)
    c = math.sqrt(w.G * math.tanh(k * 5.0) / k)
    assert abs(w.group_velocity(k, 5.0) / c - 0.5) < 1e-12  # measured 0, allowed 1e-12
    k = w.linear_k(2 * math.pi * 0.01, 0.1)
    c = math.sqrt(w.G * math.tanh(k * 0.1) / k)
    kh = k * 0.1
    # measured -1.3416e-5 against -(kh)^2/3 = -1.3414e-5, allowed 1e-8 (the next term, (kh)^4)
    assert abs(w.group_velocity(k, 0.1) / c - 1 + kh**2 / 3) < 1e-8


def test_linear_wavelength_against_the_seeds_figure_2():
    # The seed's Figure 2 (scheme.md 5), h = 0.305 m: f -> L_t (m), given to 3 decimals.
    paper = {1.25: 0.962, 1.50: 0.689, 1.75: 0.509, 2.00: 0.390}
    worst = max(abs(w.linear_wavelength(1 / f, 0.305) - L) for f, L in paper.items())
    assert worst < 1e-3  # measured 0.63 mm (1.25 Hz), allowed 1 mm (the table's last digit)


def written(name):
    files = sorted((ROOT / "results").rglob(name))
    assert files, f"no {name} under {ROOT / 'results'}"
    return [pytest.param(f, json.loads(f.read_text()), id=str(f.relative_to(ROOT / "results")))
            for f in files]


@pytest.mark.parametrize("path,d", written("wave-analysis.json"))
def test_dispersion_against_the_cpp(path, d):
    i, t = d["input"], d["theory"]
    k = w.linear_k(2 * math.pi / i["period"], i["depth"], i["gravity"])
    got = dict(k_linear=k, L_t=2 * math.pi / k, c_group=w.group_velocity(k, i["depth"], i["gravity"]),
               L_t3=w.stokes3_L(i["period"], i["depth"], i["amplitude"], i["gravity"]))
    for key, value in got.items():
        # measured at most 2.2e-16 relative (1 ulp) over the 18 files, allowed 1e-13
        assert abs(value / t[key] - 1) < 1e-13, f"{path}: {key} {value!r}, the C++ {t[key]!r}"


@pytest.mark.parametrize("path,d", written("solitary-analysis.json"))
def test_solitary_against_the_cpp(path, d):
    i, t = d["input"], d["theory"]
    kappa, c, _ = w.goring(i["amplitude"], i["depth"], i["gravity"])
    # measured 0 (the same operations), allowed 1e-13 relative
    assert abs(kappa / t["kappa"] - 1) < 1e-13, f"{path}: kappa {kappa!r}, the C++ {t['kappa']!r}"
    assert abs(c / t["celerity"] - 1) < 1e-13, f"{path}: c {c!r}, the C++ {t['celerity']!r}"
    runup = d.get("runup") or {}
    if runup.get("su_mirie") is not None:
        r = i["depth"] * w.su_mirie(i["amplitude"] / i["depth"])
        # measured 2.2e-16 relative, allowed 1e-13
        assert abs(r / runup["su_mirie"] - 1) < 1e-13, f"{path}: R {r!r}, the C++ {runup['su_mirie']!r}"

