#!/usr/bin/python3
"""Triangular water jet on a vertical wall (the seed's section 3.2, after Mokrani et al.): the peak
wall pressure against the jet angle alpha. docs/validation/triangular-jet.md describes the case and
the checks.

The case (2D, no gravity by default): a vertical slip wall at x = 0, a slip bottom at z = 0, and a
triangle of water with vertices (-L, 0), (0, 0), (-L, L tan alpha): its tip at the corner, its front
face at alpha to the horizontal, its back face vertical, moving at V0 towards the wall. The ideal
incompressible flow is self-similar in s = V0 t: the contact point climbs at V0 tan alpha, and the
peak pressure at a wall point of height z, reached about when the contact passes it at
t_c = z / (V0 tan alpha), is P_max = C(alpha) rho V0^2 at every height. The finite length L of the
jet sets the only other length: probes sit at heights z = s tan alpha with s / L from 0.05 to 0.3,
and only those with s / L >= S_STEADY are "past the transient" (the first dx of contact are the
discrete tip of the triangle).

For each run the driver writes the case (cases/<run>.toml in the results folder), runs
`houle run CASE --threads N`, and reads probes.csv (the peak probes and a line of probes every dx
along the wall, whose integral is a second estimate of the wall force) and forces.csv (the wall
force from the ghost particles, its impulse and the fluid momentum). Then table.md, summary.json
and the figures in the results folder.

    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.triangular_jet                # the sweep (alpha x n, c0 x 2)
    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.triangular_jet --quick --out DIR   # one angle, coarse; asserts
    make validate-triangular-jet [TRIANGULAR_JET_ARGS=...]

Options: --houle PATH, --angles 45 60, --resolutions 30 45 60 (L / dx), --c0-factor F (c0 = F V0),
--threads N, --gravity (keep gravity), --reuse (do not rerun a run whose run.json exists),
--analyze-only, --out DIR (results), --runs DIR (raw run output, not committed), --set KEY=VALUE
(a case override for every run, e.g. the scheme: --set 'scheme.preset="low-dissipation"').
"""

import argparse
import json
import math
import shlex
import sys
import time
from pathlib import Path

import numpy as np

from houle_tools import ROOT
from houle_tools.csv_reader import read_csv
from houle_tools.runner import clear_legacy_run, rerun_args, run_logged
from houle_tools.vtu_reader import read_vtu, snapshots

RHO0 = 1000.0
V0 = 1.0          # m/s
L = 0.1           # m, base of the triangle (the jet length)
ANGLES = [30, 45, 60, 70, 80]
RESOLUTIONS = [30, 45, 60]   # L / dx
C0_FACTOR = 20.0  # c0 = C0_FACTOR * V0
S_PROBES = [round(0.05 + 0.025 * k, 3) for k in range(17)]  # s / L = 0.05 ... 0.45
S_STEADY = 0.25   # probes with s / L >= S_STEADY are past the start-up transient
S_END = 0.5       # t_end = S_END L / V0
S_FIT = 4.0       # the fit P = C_inf + A dx / s uses the probes with s >= S_FIT dx
GAP = 0.0         # initial gap between the tip and the wall, in dx
# The apex of the triangle is lowered by this fraction of dx, so that the lattice points lying on
# the front face (at 45 deg the lattice's diagonal, z = -x) are left out whatever the rounding of
# the point-in-polygon test. Exactly on the face, each point's inclusion was decided by the last
# bit of that test: 1, 10, 1 and 15 of the 30, 45, 60 and 90 diagonal points were water in the
# sweep, 2 of 40 in the quick run (1 of 40 with the same test evaluated in plain double precision
# in Python, 4 or 9 with L changed in the 13th digit), and the mean peak moved by up to 13 %.
# The particle generator now leaves out every lattice point within 1e-6 dx of a polygon's edge
# (src/core/fluid_lattice.hpp), which gives the same particles; the nudge is kept so that the
# generated cases of the documented sweep stay as they were run.
FACE_NUDGE = 1e-6
# Tolerances of the quick check (make test; alpha = 45 deg, L/dx = 40, c0 = 20 V0), stated in
# docs/validation/triangular-jet.md. Measured with the houle of 80c697a and FACE_NUDGE.
# std / mean of the peaks past the transient: measured 8.7 % (14.5 % before FACE_NUDGE, when two
# diagonal points were water); allowed 15 %.
QUICK_STD = 0.15
# |impulse - momentum loss| / momentum loss, an identity to round-off (docs/wall-forces.md; the unit
# test of the same identity uses 1e-9): measured 9.6e-14 (9.4e-14 to 1.1e-13 with c0 or L changed
# in the 13th digit), at most 3.4e-13 over the sweep of the doc; allowed 1e-11, 30 times the
# largest. The former 1 % let through a momentum loss taken one force sample early (0.3 %).
QUICK_MOMENTUM = 1e-11
# Peak wall pressure below the water-hammer pressure rho c0 V0 (a physical bound: the pressure of a
# weakly compressible jet stopped dead), for the largest raw sample of every wall probe, the peak
# probes and the line: measured 6.09 rho V0^2 (probe w001, t = 3.9 ms; 11.6 before FACE_NUDGE),
# allowed 20 rho V0^2 (c0 = 20 V0).
# Regression band (not a theory bound): the mean smoothed peak past the transient, cp_mean,
# measured 2.3821 rho V0^2, the same to 5e-14 (relative) with c0 or L changed in the 13th digit
# or on 2 threads; allowed 2.382 +- 3 %, outside of which a 10 % change of the peaks falls. It is
# made for the default quick case only (QUICK_BAND_CASE).
QUICK_CP_MEAN = 2.382
QUICK_CP_BAND = 0.03
QUICK_BAND_CASE = dict(alpha=45, n=40, c0_factor=20.0, L=0.1, s_end=0.5, gap=0.0, gravity=False)


def wagner(alpha_deg):
    """Wagner's flat-impact estimate p_max / (rho V0^2) = (pi^2 / 8) tan^2 alpha (valid near 90)."""
    return math.pi ** 2 / 8.0 * math.tan(math.radians(alpha_deg)) ** 2


def probe_positions(s_end):
    """s / L of the peak probes: every 0.025 from 0.05 to s_end - 0.05."""
    return [round(0.05 + 0.025 * k, 3) for k in range(int(round((s_end - 0.1) / 0.025)) + 1)]


def run_name(alpha, n, c0f):
    # Runs advanced further than the default S_END are kept apart from the sweep's.
    suffix = "" if S_END == 0.5 else f"_s{S_END:g}"
    return f"a{alpha:02d}_n{n:03d}_c{c0f:g}{suffix}"


def layout(alpha, n, c0f):
    t = math.tan(math.radians(alpha))
    dx = L / n
    height = L * t
    probes = [(f"p{k:02d}", s * L * t, s) for k, s in enumerate(S_PROBES)]
    # The line of probes for the pressure integral: every dx from dx/2 up to where the contact
    # point is at t_end, plus a margin for the jet root.
    z_top = min(height, 1.5 * S_END * L * t)
    line = [(f"w{k:03d}", (k + 0.5) * dx) for k in range(int(z_top / dx))]
    # Samples: 20 per contact-passage of one dx, but not below the step size scale.
    dt_sample = max(dx / (V0 * t) / 20.0, 0.05 * dx / (c0f * V0))
    gap = GAP * dx
    return dict(alpha=alpha, n=n, c0f=c0f, tan=t, dx=dx, height=height,
                apex=height - FACE_NUDGE * dx, probes=probes,
                line=line, t_end=S_END * L / V0 + gap / V0, dt_sample=dt_sample, c0=c0f * V0,
                gap=gap)


def write_case(lay, path, gravity):
    a, dx, h, g0 = lay["alpha"], lay["dx"], lay["height"], lay["gap"]
    g = "[0.0, -9.81]" if gravity else "[0.0, 0.0]"
    lines = [
        f"# Triangular jet on a vertical wall, alpha = {a} deg, L / dx = {lay['n']}, "
        f"c0 = {lay['c0']:g} V0.",
        "# Generated by houle_tools.validation.triangular_jet (docs/validation/triangular-jet.md).",
        "[simulation]",
        "dimension = 2",
        f"dx = {dx!r}",
        f"c0 = {lay['c0']!r}",
        f"gravity = {g}",
        f"t_end = {lay['t_end']!r}",
        "",
        "[domain]",
        f"min = [{-1.5 * L - g0!r}, {-0.5 * L!r}]",
        f"max = [{0.5 * L!r}, {max(30.0 * h, 3.0)!r}]",
        "",
        "[output]",
        f"interval = {lay['t_end'] / 12!r}",
        'fields = ["velocity", "pressure"]',
        f"probe_interval = {lay['dt_sample']!r}",
        f"diagnostics_interval = {lay['t_end'] / 100!r}",
        "forces = true",
        f"force_interval = {lay['dt_sample']!r}",
        "",
        "[[fluid]]",
        'type = "polygon"',
        f"vertices = [[{-L - g0!r}, 0.0], [{-g0!r}, 0.0], [{-L - g0!r}, {lay['apex']!r}]]",
        f"velocity = [{V0!r}, 0.0]",
        "hydrostatic = false",
        "",
        "[[wall]]",
        'name = "wall"',
        "point = [0.0, 0.0]",
        "normal = [-1.0, 0.0]",
        "",
        "[[wall]]",
        'name = "bottom"',
        "point = [0.0, 0.0]",
        "normal = [0.0, 1.0]",
    ]
    for name, z, _ in lay["probes"]:
        lines += ["", "[[probe]]", f'name = "{name}"', f"point = [0.0, {z!r}]"]
    for name, z in lay["line"]:
        lines += ["", "[[probe]]", f'name = "{name}"', f"point = [0.0, {z!r}]"]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")


def run(houle, case, out, threads, settings=()):
    clear_legacy_run(out, "log.txt")
    out.mkdir(parents=True, exist_ok=True)
    cmd = [str(houle), "run", str(case), "--out", str(out), "--threads", str(threads),
           *[a for s in settings for a in ("--set", s)], *rerun_args("log.txt")]
    start = time.time()
    run_logged(cmd, out / "log.txt", env={"OMP_NUM_THREADS": str(threads), "PATH": "/usr/bin:/bin"})
    return time.time() - start


def smooth(t, p, tau):
    """Centred moving average of p over the time tau = dx / (V0 tan alpha) the contact point takes
    to climb one particle spacing: it removes the acoustic noise of weakly compressible SPH
    (periods of order dx / c0, 20 to 40 times shorter) and keeps the impact peak, whose width is
    several tau and grows with the height."""
    dt = float(np.median(np.diff(t)))
    w = max(1, int(round(tau / dt)))
    if w % 2 == 0:
        w += 1
    kernel = np.ones(w) / w
    padded = np.concatenate([np.full(w // 2, p[0]), p, np.full(w // 2, p[-1])])
    return np.convolve(padded, kernel, mode="valid")


def analyze(lay, out):
    """Peaks per probe, the self-similarity spread, the momentum check, the pressure integral."""
    pr = read_csv(out / "probes.csv")
    fo = read_csv(out / "forces.csv")
    info = json.loads((out / "run.json").read_text())
    t = pr["time"]
    q = RHO0 * V0 ** 2
    peaks = []
    tau = lay["dx"] / (V0 * lay["tan"])
    for name, z, s in lay["probes"]:
        p = smooth(t, pr[name], tau)
        k = int(np.argmax(p))
        t_c = (lay["gap"] + z / lay["tan"]) / V0
        peaks.append(dict(probe=name, z=z, s=s, cp_max=float(p[k] / q), t_peak=float(t[k]),
                          cp_max_raw=float(np.max(pr[name]) / q), t_contact=t_c,
                          steady=s >= S_STEADY - 1e-12))
    # The peaks depend on s / dx (not on s / L): fit P = C_inf + A dx / s, C_inf being the
    # extrapolation to a contact region infinitely larger than the particles.
    fit = [(lay["dx"] / (p["s"] * L), p["cp_max"]) for p in peaks
           if p["s"] * L >= S_FIT * lay["dx"]]
    fx, fy = np.array(fit).T
    slope, c_inf = np.polyfit(fx, fy, 1)
    steady = [p["cp_max"] for p in peaks if p["steady"]]
    mean = float(np.mean(steady))
    spread = float((max(steady) - min(steady)) / mean)
    std = float(np.std(steady) / mean)
    # Peak time against the contact time, as a lag in units of the contact-passage time of dx.
    lags = [(p["t_peak"] - p["t_contact"]) * V0 * lay["tan"] / lay["dx"] for p in peaks
            if p["steady"]]
    # Momentum: the fluid's loss of x momentum equals the wall's impulse (force on the wall is
    # minus the force on the fluid); the bottom's x impulse is reported beside it.
    loss = fo["momentum_x"][0] - fo["momentum_x"][-1]
    imp_wall = -fo["wall_impulse_x"][-1]
    imp_bottom = -fo["bottom_impulse_x"][-1]
    momentum_error = float((imp_wall + imp_bottom - loss) / loss)
    # The same balance without the safeguard's reflections (the ghost force alone).
    kick_wall = (-fo["wall_safeguard_x"][-1] - fo["bottom_safeguard_x"][-1]
                 if "wall_safeguard_x" in fo else 0.0)
    momentum_error_ghosts = float((imp_wall + imp_bottom - kick_wall - loss) / loss)
    # Second estimate: integral of the probed pressure along the wall, in time too.
    zs = np.array([z for _, z in lay["line"]])
    pz = np.vstack([pr[name] for name, _ in lay["line"]])
    # The line starts at dx/2: add the strip [0, dx/2] with the first value.
    f_pressure = np.trapz(pz, zs, axis=0) + pz[0] * zs[0]
    ft = fo["time"]
    f_ghost = np.interp(t, ft, -fo["wall_fx"])
    # The largest raw sample of every wall probe (peak probes and line), for the water-hammer bound.
    wall_probes = [name for name, _, _ in lay["probes"]] + [name for name, _ in lay["line"]]
    p_max = {name: float(np.max(pr[name])) for name in wall_probes}
    p_wall_max_probe = max(p_max, key=p_max.get)
    imp_pressure = float(np.trapz(f_pressure, t))
    imp_ghost_sampled = float(np.trapz(f_ghost, t))
    return dict(
        alpha=lay["alpha"], n=lay["n"], c0_factor=lay["c0f"], dx=lay["dx"],
        particles=info["particles"]["fluid"], steps=info["steps"],
        wall_time=info["wall_time"], wall_crossings=info["wall_crossings"]["total"],
        peaks=peaks, cp_mean=mean, cp_spread=spread, cp_std=std, cp_inf=float(c_inf),
        cp_slope=float(slope),
        lag_dx_mean=float(np.mean(lags)), lag_dx_min=float(np.min(lags)),
        lag_dx_max=float(np.max(lags)), momentum_loss=float(loss), wall_impulse=float(imp_wall),
        bottom_impulse_x=float(imp_bottom), momentum_error=momentum_error,
        safeguard_share=float(kick_wall / imp_wall), momentum_error_ghosts=momentum_error_ghosts,
        pressure_impulse=imp_pressure, pressure_impulse_ratio=imp_pressure / imp_ghost_sampled,
        p_wall_max=p_max[p_wall_max_probe], p_wall_max_probe=p_wall_max_probe,
        t_end=lay["t_end"])


# ----------------------------------------------------------------------------------------------
# Figures


def plot_histories(lay, out, res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pr = read_csv(out / "probes.csv")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for p in res["peaks"]:
        tc = p["t_contact"]
        ls = "-" if p["steady"] else ":"
        raw = pr[p["probe"]] / (RHO0 * V0 ** 2)
        sm = smooth(pr["time"], raw, lay["dx"] / (V0 * lay["tan"]))
        line, = ax[0].plot(pr["time"] * 1e3, raw, ls, lw=0.5, alpha=0.5)
        ax[0].plot(pr["time"] * 1e3, sm, ls, lw=1.2, color=line.get_color(),
                   label=f"z = {p['z'] * 1e3:.1f} mm")
        ax[1].plot(pr["time"] / tc, sm, ls, lw=1, color=line.get_color())
    ax[0].set_xlabel("t (ms)")
    ax[0].set_ylabel("P / (rho V0^2)")
    ax[0].legend(fontsize=6, ncol=2)
    ax[1].set_xlabel("t / t_c,  t_c = z / (V0 tan alpha) (smoothed over dx / (V0 tan alpha))")
    ax[1].set_xlim(0.0, 3.0)
    ax[1].axvline(1.0, color="k", lw=0.5)
    fig.suptitle(f"alpha = {lay['alpha']} deg, L/dx = {lay['n']}, c0 = {lay['c0f']:g} V0: "
                 f"pressure at the wall probes (dotted: start-up transient)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_snapshot(lay, out, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    # The snapshot closest to the contact passing the middle probe.
    t_mid = S_PROBES[-1] * L / V0
    tm, f = min(snapshots(out), key=lambda e: abs(e[0] - t_mid))
    d = read_vtu(f)
    x = d["Points"]
    p = d["pressure"] / (RHO0 * V0 ** 2)
    fig, ax = plt.subplots(figsize=(6, 5))
    zmax = min(lay["height"], 2.0 * S_END * L * lay["tan"])
    sel = x[:, 1] < zmax
    sc = ax.scatter(x[sel, 0] * 1e3, x[sel, 1] * 1e3, c=p[sel], s=2, cmap="viridis",
                    vmin=0, vmax=max(1.0, np.percentile(p[sel], 99.5)))
    fig.colorbar(sc, label="P / (rho V0^2)")
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("z (mm)")
    ax.set_title(f"alpha = {lay['alpha']} deg, t = {tm * 1e3:.1f} ms (L/dx = {lay['n']})")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_peaks(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    a = np.linspace(30, 85, 100)
    ax.semilogy(a, [wagner(x) for x in a], "k--", lw=1, label="Wagner (pi^2/8) tan^2 alpha")
    for c in sorted({r["c0_factor"] for r in results}):
        ax.axhline(c, color="grey", lw=0.8, ls=":")
        ax.text(31, c * 1.05, f"rho c0 V0, c0 = {c:g} V0", fontsize=7, color="grey")
    keys = sorted({(r["n"], r["c0_factor"]) for r in results})
    for n, c in keys:
        rs = sorted([r for r in results if r["n"] == n and r["c0_factor"] == c],
                    key=lambda r: r["alpha"])
        al = [r["alpha"] for r in rs]
        m = np.array([r["cp_mean"] for r in rs])
        lo = np.array([min(p["cp_max"] for p in r["peaks"] if p["steady"]) for r in rs])
        hi = np.array([max(p["cp_max"] for p in r["peaks"] if p["steady"]) for r in rs])
        ax.errorbar(al, m, yerr=[m - lo, hi - m], marker="o", ms=4, capsize=3,
                    label=f"houle L/dx = {n}, c0 = {c:g} V0")
    ax.set_xlabel("alpha (deg)")
    ax.set_ylabel("P_max / (rho V0^2)")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_collapse(results, path, by="dx"):
    """Peak at every probe against s / dx (the contact's advance in particle spacings; by="dx") or
    s / L (its advance in jet lengths; by="L"), one panel per angle, one curve per run: where the
    curves of different resolutions fall on one another, that length governs the peak."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    angles = sorted({r["alpha"] for r in results})
    fig, axes = plt.subplots(1, len(angles), figsize=(3.2 * len(angles), 3.4), squeeze=False)
    for ax, a in zip(axes[0], angles):
        for r in sorted([r for r in results if r["alpha"] == a],
                        key=lambda r: (r["c0_factor"], r["n"])):
            x = [p["s"] * (r["n"] if by == "dx" else 1.0) for p in r["peaks"]]
            y = [p["cp_max"] for p in r["peaks"]]
            ax.plot(x, y, "o-" if r["c0_factor"] == min(q["c0_factor"] for q in results) else "s--",
                    ms=3, lw=1, label=f"L/dx = {r['n']}, c0 = {r['c0_factor']:g} V0")
        ax.set_title(f"alpha = {a} deg")
        ax.set_xlabel(f"s / {by}")
        ax.grid(True, lw=0.3)
    axes[0][0].set_ylabel("P_max / (rho V0^2)")
    axes[0][0].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------------------------------------
# Report


def table(results):
    rows = ["| alpha | L/dx | c0/V0 | particles | P_max/(rho V0^2) mean | spread (max-min)/mean "
            "| std/mean | C_inf (fit) | peak lag (dx/(V0 tan a)) | momentum error | safeguard share "
            "| error without it | pressure/ghost impulse | crossings | wall time (s) | Wagner |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(results, key=lambda r: (r["c0_factor"], r["alpha"], r["n"])):
        rows.append(
            f"| {r['alpha']} | {r['n']} | {r['c0_factor']:g} | {r['particles']} "
            f"| {r['cp_mean']:.3f} | {100 * r['cp_spread']:.1f} % | {100 * r['cp_std']:.1f} % "
            f"| {r['cp_inf']:.2f} "
            f"| {r['lag_dx_mean']:+.2f} [{r['lag_dx_min']:+.2f}, {r['lag_dx_max']:+.2f}] "
            f"| {100 * r['momentum_error']:+.4f} % | {100 * r['safeguard_share']:.2f} % "
            f"| {100 * r['momentum_error_ghosts']:+.2f} % | {r['pressure_impulse_ratio']:.3f} "
            f"| {r['wall_crossings']} | {r['wall_time']:.0f} | {wagner(r['alpha']):.2f} |")
    return "\n".join(rows)


def peaks_table(results):
    rows = ["| alpha | L/dx | c0/V0 | " + " | ".join(f"s/L={s:g}" for s in S_PROBES) + " |",
            "|---|---|---|" + "---|" * len(S_PROBES)]
    for r in sorted(results, key=lambda r: (r["c0_factor"], r["alpha"], r["n"])):
        rows.append(f"| {r['alpha']} | {r['n']} | {r['c0_factor']:g} | "
                    + " | ".join(f"{p['cp_max']:.2f}" for p in r["peaks"]) + " |")
    return "\n".join(rows)


def convergence(results, c0f):
    """Resolution (finest two) and c0 (doubled) changes of the mean peak past the transient and
    of the extrapolated C_inf, per angle."""
    lines = ["| alpha | finest two L/dx | change of mean | change of C_inf | c0 doubled at L/dx "
             "| change of mean | change of C_inf |", "|---|---|---|---|---|---|---|"]
    by = {(r["alpha"], r["n"], r["c0_factor"]): r for r in results}

    def change(r1, r2, key):
        return f"{100 * (r2[key] / r1[key] - 1):+.1f} %"

    for a in sorted({r["alpha"] for r in results}):
        ns = sorted(n for (aa, n, c) in by if aa == a and c == c0f)
        cells = ["", "", ""]
        if len(ns) >= 2:
            r1, r2 = by[(a, ns[-2], c0f)], by[(a, ns[-1], c0f)]
            cells = [f"{ns[-2]} -> {ns[-1]}", change(r1, r2, "cp_mean"), change(r1, r2, "cp_inf")]
        doubled = [n for n in ns if (a, n, 2 * c0f) in by]
        c_cells = [", ".join(str(n) for n in doubled),
                   ", ".join(change(by[(a, n, c0f)], by[(a, n, 2 * c0f)], "cp_mean")
                             for n in doubled),
                   ", ".join(change(by[(a, n, c0f)], by[(a, n, 2 * c0f)], "cp_inf")
                             for n in doubled)]
        lines.append(f"| {a} | " + " | ".join(cells + c_cells) + " |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    ap.add_argument("--houle", default=str(ROOT / "build" / "houle"))
    ap.add_argument("--out", default=None)
    ap.add_argument("--runs", default=None)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--angles", type=int, nargs="+", default=None)
    ap.add_argument("--resolutions", type=int, nargs="+", default=None)
    ap.add_argument("--c0-factor", type=float, default=C0_FACTOR)
    ap.add_argument("--c0-doubling", type=int, nargs="*", default=None,
                    help="L/dx of the runs with c0 doubled (default: the middle resolution)")
    ap.add_argument("--jet-length", type=float, default=0.1,
                    help="base L of the triangle (m), default 0.1")
    ap.add_argument("--gap", type=float, default=GAP,
                    help="initial gap between the tip and the wall, in dx")
    ap.add_argument("--s-end", type=float, default=S_END,
                    help="advance of the jet at t_end, in L (default 0.5); probes up to s_end - 0.05")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--gravity", action="store_true")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--analyze-only", action="store_true")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a case override passed to every run (houle run --set), e.g. "
                         "'scheme.preset=\"low-dissipation\"'")
    args = ap.parse_args()
    globals()["L"] = args.jet_length
    globals()["GAP"] = args.gap
    globals()["S_END"] = args.s_end
    globals()["S_PROBES"] = probe_positions(args.s_end)

    if args.quick:
        angles = args.angles or [45]
        resolutions = args.resolutions or [40]
        doubling = args.c0_doubling or []
        out = Path(args.out or ROOT / "results" / "triangular-jet" / "quick")
    else:
        angles = args.angles or ANGLES
        resolutions = args.resolutions or RESOLUTIONS
        doubling = (args.c0_doubling if args.c0_doubling is not None
                    else [resolutions[len(resolutions) // 2]])
        out = Path(args.out or ROOT / "results" / "triangular-jet")
    runs_dir = Path(args.runs) if args.runs else (
        out / "runs" if args.quick else ROOT / "out" / "triangular-jet")
    c0f = args.c0_factor
    # Cheapest first, so that an interrupted sweep has complete coarse levels.
    plan = [(a, n, c0f) for n in resolutions[:-1] for a in angles]
    plan += [(a, n, 2 * c0f) for n in doubling for a in angles]
    plan += [(a, n, c0f) for n in resolutions[-1:] for a in angles]

    out.mkdir(parents=True, exist_ok=True)
    results = []
    missing = []
    for a, n, c in plan:
        lay = layout(a, n, c)
        name = run_name(a, n, c)
        case = out / "cases" / f"{name}.toml"
        rdir = runs_dir / name
        if not args.analyze_only:
            write_case(lay, case, args.gravity)
            if not (args.reuse and (rdir / "run.json").exists()):
                print(f"running {name} ...", flush=True)
                wall = run(args.houle, case, rdir, args.threads, args.set)
                print(f"  {name}: {wall:.0f} s", flush=True)
        if not (rdir / "run.json").exists():
            # A run of the plan without its result fails the driver (after the others are
            # tabulated), so that a check cannot pass on fewer runs than it was asked for.
            print(f"  {name}: NO RESULT: {rdir / 'run.json'} is missing", flush=True)
            missing.append(name)
            continue
        r = analyze(lay, rdir)
        results.append(r)
        print(f"  {name}: P_max/(rho V0^2) = {r['cp_mean']:.3f}, spread "
              f"{100 * r['cp_spread']:.1f} %, momentum error {100 * r['momentum_error']:+.4f} %",
              flush=True)
        plot_histories(lay, rdir, r, out / f"pressure_{name}.png")
        if n == max(resolutions) and c == c0f or args.quick:
            plot_snapshot(lay, rdir, out / f"snapshot_{name}.png")

    out.mkdir(parents=True, exist_ok=True)
    if results:
        plot_peaks(results, out / "peak_pressure_vs_alpha.png")
        plot_collapse(results, out / "peak_vs_s_over_dx.png")
        plot_collapse(results, out / "peak_vs_s_over_L.png", by="L")
    # The command as anyone reruns it: without the paths of this machine (--houle's included).
    argv, skip = [], False
    for a in sys.argv[1:]:
        if not skip and a != "--houle" and not a.startswith("/"):
            argv.append(a)
        skip = a == "--houle"
    cmd = "PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.triangular_jet " + " ".join(
        shlex.quote(a) for a in argv)
    text = ["# Triangular jet: peak wall pressure against alpha\n",
            f"Made by `{cmd.strip()}` (docs/validation/triangular-jet.md). V0 = {V0} m/s, "
            f"L = {L} m, rho0 = {RHO0} kg/m^3, no gravity{' (gravity on)' if args.gravity else ''}; "
            f"peaks past the transient: s/L >= {S_STEADY}.\n",
            "## Summary\n", table(results), "\n## Peak P_max/(rho V0^2) at every probe\n",
            peaks_table(results), "\n## Resolution and sound speed\n", convergence(results, c0f),
            ""]
    (out / "table.md").write_text("\n".join(text) + "\n")
    (out / "summary.json").write_text(json.dumps(results, indent=1) + "\n")
    print((out / "table.md").read_text())

    failed = [f"run {name}: no result (run.json missing in {runs_dir / name})" for name in missing]
    made = passed = 0
    if args.quick:
        if not results:
            failed.append("no run analysed: no check could be made")
        case = dict(L=L, s_end=S_END, gap=GAP, gravity=args.gravity)
        for r in results:
            for text, ok in quick_checks(r, case):
                made += 1
                passed += ok
                print(f"  {'ok' if ok else 'FAILED'}: {text}")
                if not ok:
                    failed.append(text)
        print(f"quick check: {made} checks made, "
              + ("all passed" if made and passed == made else f"{passed} passed"))
    else:
        print(f"{len(results)} of {len(plan)} runs analysed (the sweep makes no pass/fail check)")
    if failed:
        print(f"FAILED ({len(failed)}):\n  " + "\n  ".join(failed))
        return 1
    return 0


def quick_checks(r, case):
    """[(text, ok)]: the checks of the quick mode on one analysed run (the tolerances above)."""
    tag = f"alpha {r['alpha']}, L/dx {r['n']}, c0 {r['c0_factor']:g} V0"
    q = RHO0 * V0 ** 2
    c0 = r["c0_factor"] * V0
    hammer = RHO0 * c0 * V0
    checks = [
        (f"{tag}: scatter of the peaks (std/mean) {100 * r['cp_std']:.1f} % <= "
         f"{100 * QUICK_STD:.0f} %", r["cp_std"] <= QUICK_STD),
        (f"{tag}: momentum error |impulse - loss| / loss {abs(r['momentum_error']):.2e} <= "
         f"{QUICK_MOMENTUM:.0e}", abs(r["momentum_error"]) <= QUICK_MOMENTUM),
        (f"{tag}: largest wall pressure {r['p_wall_max'] / q:.2f} rho V0^2 (probe "
         f"{r['p_wall_max_probe']}) < water hammer rho c0 V0 = {hammer / q:.1f} rho V0^2",
         r["p_wall_max"] < hammer),
    ]
    this = dict(alpha=r["alpha"], n=r["n"], c0_factor=r["c0_factor"], **case)
    if this == QUICK_BAND_CASE:
        lo, hi = QUICK_CP_MEAN * (1 - QUICK_CP_BAND), QUICK_CP_MEAN * (1 + QUICK_CP_BAND)
        checks.append((f"{tag}: mean peak past the transient {r['cp_mean']:.4f} rho V0^2 in the "
                       f"regression band {QUICK_CP_MEAN} +- {100 * QUICK_CP_BAND:.0f} % "
                       f"[{lo:.3f}, {hi:.3f}]", lo <= r["cp_mean"] <= hi))
    else:
        print(f"  (regression band of the mean peak not made: it was measured for "
              f"{QUICK_BAND_CASE}, this run is {this})")
    print(f"  (Wagner's flat-impact estimate at {r['alpha']} deg, valid near 90 deg only: "
          f"{wagner(r['alpha']):.2f} rho V0^2; mean peak {r['cp_mean']:.2f})")
    return checks


if __name__ == "__main__":
    sys.exit(main())
