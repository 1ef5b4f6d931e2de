#!/usr/bin/python3
"""Wave-flume validation (scheme.md 5, the seed's Figure 2): regular waves of f = 1.25, 1.5, 1.75
and 2.0 Hz, a = 0.02 m, in h = 0.305 m of water.

For each frequency the driver
  1. writes results/wave-flume[/quick]/cases/flume_fX.XX.toml: cases/wave_flume_2d.toml with its
     gauges replaced by gauges every L/8 of the linear wavelength L of that frequency;
  2. runs `houle run CASE --set ...` with the flume scaled by L (damping from x_d = 2 h + 3 L,
     2 h + 2 L in the reflection check, one wavelength long, end wall at x_d + L), the paddle's
     period, a 2-period ramp, dx and t_end;
  3. runs `houle analyze-waves RUN --period T --depth h --amplitude a` (wave-analysis.json);
then writes table.md, summary.json and the figures (*.png) in the results folder.

    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume            # full: dx = 0.0125 m, long enough for K_r
    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume --quick    # dx = 0.025 m, incident window only
    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume --reflection-check   # dx = 0.025 m, K_r of the zone
    make validate-wave-flume [WAVE_FLUME_ARGS="--quick"]

Options: --houle PATH (default build/houle), --freqs 1.5 2.0, --threads N, --dx, --analyze-only
(re-analyse and re-plot existing runs), --out DIR, --mpi N (run houle on N processes with
mpirun; --mpiexec names it), --compare-with DIR (exit 1 unless every figure of the table agrees
with the summary.json of DIR, e.g. the serial run's, to --compare-tolerance).
See docs/validation/wave-flume.md.
"""

import argparse
import json
import math
import os
import sys
import time
from pathlib import Path

from houle_tools import ROOT
from houle_tools.csv_reader import read_csv
from houle_tools.mpi import add_mpiexec_option, allow_root, mpirun
from houle_tools.runner import clear_legacy_run, rerun_args, run_logged
from houle_tools.wave_theory import group_velocity, linear_k, stokes3_L

BASE_CASE = ROOT / "cases" / "wave_flume_2d.toml"
DEPTH = 0.305
AMPLITUDE = 0.02
FREQS = [1.25, 1.5, 1.75, 2.0]
# The quick mode (dx = 0.025 m, 12 layers) runs the longest wave only: 39 particles per
# wavelength; the shorter waves need the full resolution (docs/validation/wave-flume.md).
QUICK_FREQS = [1.25]
# Targets of the full mode (the issue's): wavelength against third order at the measured
# amplitude, amplitude against the paddle's target, reflection (Mansard & Funke), height decay per
# wavelength (1 - exp(-rate L_s)).
TARGETS_FULL = dict(wavelength=0.015, amplitude=0.10, reflection=0.05, decay=0.02)
# The quick mode is a coarse check of the whole chain (paddle, propagation, analysis) at 12 layers:
# its bounds are what 12 layers can deliver at 1.25 Hz (measured -2.3 %, 0.88 a, 5.8 % per
# wavelength; the standing-wave test shows the first-order numerical damping behind the decay),
# and no reflection (its record stops before the reflected wave is steady).
TARGETS_QUICK = dict(wavelength=0.03, amplitude=0.15, reflection=None, decay=0.08)
# The reflection check (--reflection-check): the quick mode's resolution and wave, a working
# section of 2 L instead of 3 (the shortest that leaves the phase slope 4 used gauges, so that
# K_r is computed with the measured k), run until the reflected window holds 3 periods. It asserts
# the full mode's K_r target (scheme.md 5: the damping zone reflects less than 5 %); the
# wavelength and amplitude bounds of the quick mode make sure K_r is read on the intended wave
# (the decay is not fitted well over 4 gauges and is not checked). Measured at 80c697a: K_r 0.013
# (Mansard & Funke; Goda & Suzuki median 0.037; pre-reflection noise floor 0.001), wavelength
# +0.6 % against L_t3(a_meas), amplitude 0.926 a; the full mode's layout at this dx gave K_r 0.018
# (docs/validation/wave-flume.md, resolution study). A damping zone 0.1 m long (L/10) gives
# K_r 0.52, one of 0.025 m without relaxation 0.80. Allowed: K_r < 0.05 (the target).
TARGETS_REFLECTION = dict(wavelength=0.03, amplitude=0.15, reflection=0.05, decay=None)
REFLECTION_FREQS = [1.25]
# Working section (from 2 h to the damping zone) in wavelengths, per mode.
WORKING_WAVELENGTHS = dict(full=3.0, quick=3.0, reflection=2.0)
RAMP_PERIODS = 2.0
MARGIN_PERIODS = 1.0
# The seed's Figure 2 (scheme.md 5): f -> (L_s, L_t, L_t3, (L_s-L_t)/L_t, (L_s-L_t3)/L_t3, a/L_s)
PAPER = {
    1.25: (0.967, 0.962, 0.978, 0.006, -0.012, 0.021),
    1.50: (0.697, 0.689, 0.711, 0.011, -0.020, 0.029),
    1.75: (0.523, 0.509, 0.540, 0.027, -0.032, 0.038),
    2.00: (0.412, 0.390, 0.431, 0.056, -0.044, 0.049),
}

# What the driver writes into each run's folder beside houle's outputs (houle run --own).
RUN_FILES = ("command.txt", "run.log", "analyze.log")


def layout(f, dx, mode):
    """The flume of frequency f, scaled with its linear wavelength (see the module docstring);
    mode is "full", "quick" or "reflection"."""
    T = 1.0 / f
    k = linear_k(2 * math.pi * f, DEPTH)
    L = 2 * math.pi / k
    cg = group_velocity(k, DEPTH)
    x_d = 2 * DEPTH + WORKING_WAVELENGTHS[mode] * L
    step = 0.025  # the end wall on a multiple of the coarse dx (and of dx/2, dx/4)
    x_e = math.ceil((x_d + L) / step) * step
    gauges = []
    i = 1
    while i * L / 8 < x_e - L / 16:
        gauges.append(round(i * L / 8, 5))
        i += 1
    t_r = RAMP_PERIODS * T
    m = MARGIN_PERIODS * T
    if mode == "quick":
        # Incident windows only, down to the end of that of the gauge 1.5 L beyond the first used
        # one (x = 2 h): the profile of the zero-crossing estimate then still has a window, and
        # every used gauge keeps at least that much; no reflected window.
        t_end = (2 * x_d - (2 * DEPTH + 1.5 * L)) / cg + 0.1
    else:
        # Three whole periods of steady incident + reflected waves at the reflection gauges (the
        # wavelength before the damping zone): the window rule of src/waves/flume_analysis.hpp.
        t_end = t_r + (2 * x_e - (x_d - L)) / cg + m + 3 * T + 0.05
    t_end = math.ceil(t_end * 10) / 10
    return dict(f=f, T=T, L=L, cg=cg, x_d=x_d, x_e=x_e, gauges=gauges, t_end=t_end, dx=dx)


def wall_indices(text):
    import tomllib

    case = tomllib.loads(text)
    names = [w.get("name", "") for w in case["wall"]]
    return names.index("paddle"), names.index("end")


def case_without_gauges(text):
    out, skipping = [], False
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("["):
            skipping = s == "[[gauge]]"
        if not skipping:
            out.append(line)
    return "\n".join(out).rstrip() + "\n"


def write_case(lay, path):
    text = case_without_gauges(BASE_CASE.read_text())
    head = (f"# Generated by houle_tools.validation.wave_flume from cases/wave_flume_2d.toml: its gauges\n"
            f"# replaced by gauges every L/8 for f = {lay['f']} Hz (L = {lay['L']:.4f} m, linear);\n"
            f"# the flume itself is scaled by --set on the command line (command.txt).\n")
    g = "".join(f'\n[[gauge]]\nname = "g{i + 1:02d}"\nposition = [{x}]\n'
                for i, x in enumerate(lay["gauges"]))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(head + text + g)


def fmt_pct(x):
    return "" if x is None else f"{100 * x:+.1f} %"


def fmt_num(x, spec=".4f"):
    return "n/a" if x is None else format(x, spec)


def kr_of(refl):
    """(K_r Mansard-Funke, K_r Goda-Suzuki median, window) of the reflected window, else the
    pre-reflection noise floor."""
    for key, tag in (("reflected_window", ""), ("incident_window_noise_floor", "*")):
        r = refl.get(key)
        if r and r.get("mansard_funke"):
            return r["mansard_funke"]["K_r"], r["goda_suzuki"]["K_r_median"], tag
    return None, None, ""


def check_targets(rows, targets):
    """Prints one line per frequency and target (a target of None is not checked); returns the
    number of checks made and the list of misses. A figure the analysis could not make counts as
    a miss, and so does a K_r that is only the pre-reflection noise floor (no reflected window)."""
    misses, made = [], 0
    for r in rows:
        checks = [("wavelength vs L_t3(a_meas)", r["err_t3m"], targets["wavelength"]),
                  ("amplitude vs target", None if r["amp_ratio"] is None else r["amp_ratio"] - 1,
                   targets["amplitude"]),
                  ("height decay per wavelength",
                   None if r["decay"] is None else 1 - math.exp(-r["decay"] * r["L_s"]),
                   targets["decay"]),
                  ("reflection K_r (Mansard & Funke)", r["kr_mf"] if r["kr_tag"] == "" else None,
                   targets["reflection"])]
        for name, value, tol in checks:
            if tol is None:
                continue
            made += 1
            ok = value is not None and abs(value) <= tol
            print(f"  f = {r['f']:.2f} Hz  {name:34s} {'n/a' if value is None else f'{value:+.4f}'}"
                  f"  (|.| <= {tol:g})  {'ok' if ok else 'MISSED'}")
            if not ok:
                misses.append(f"f = {r['f']:.2f} Hz: {name}")
    return made, misses


# Figures that are fractions near zero (a wavelength's error, the decay per wavelength, the
# reflection coefficient): a relative difference of two of them is ill-conditioned (err_t of
# -1.8e-3 changed by 2e-5 is "1.2 %"), so they are compared absolutely, to COMPARE_FLOOR: 0.1 %,
# 15-50 times below the targets they are checked against (1.5 % of the wavelength, 2 % decay per
# wavelength, K_r 5 %). Measured between 1 and 2 processes (quick mode, 1.25 Hz): 2e-5 to 4e-4.
COMPARE_FLOOR = 1e-3


def compare_tables(rows, other_dir, tolerance):
    """Exits 1 unless every figure of `rows` equals that of other_dir/summary.json to `tolerance`
    relative, or to COMPARE_FLOOR absolute for the fractions near zero (err_*, decay, kr_*): a run
    on several processes against the serial one (they differ by round-off, which SPH amplifies
    over the run, docs/cluster.md)."""
    other = {r["f"]: r["row"] for r in json.loads((other_dir / "summary.json").read_text())}
    worst, bad = 0.0, []
    for r in rows:
        o = other.get(r["f"])
        if o is None:
            bad.append(f"f = {r['f']:.2f} Hz is not in {other_dir}")
            continue
        for k, v in r.items():
            if not isinstance(v, (int, float)) or isinstance(v, bool) or k == "f":
                continue
            w = o.get(k)
            if w is None:
                bad.append(f"f = {r['f']:.2f} Hz: {k} is missing in {other_dir}")
                continue
            fraction = k.startswith(("err_", "kr_")) or k == "decay"
            d = abs(v - w) / max(abs(w), 1e-12)
            if fraction:  # absolute, in units of the tolerance's scale
                d = abs(v - w) * tolerance / COMPARE_FLOOR
            worst = max(worst, d)
            how = "absolute" if fraction else "relative"
            print(f"  f = {r['f']:.2f} Hz  {k:10s} {v:+.6e} vs {w:+.6e}  {how} {abs(v - w) if fraction else d:.1e}")
            if not d <= tolerance:
                bad.append(f"f = {r['f']:.2f} Hz: {k} differs by {d:.1e}")
    print(f"against {other_dir}: largest difference {worst:.1e} of the tolerance's scale "
          f"(tolerance {tolerance:g} relative, {COMPARE_FLOOR:g} absolute for err_*, decay, kr_*)")
    if bad:
        sys.exit("; ".join(bad))


def write_table(rows, out, mode_line):
    lines = [
        "# Wave-flume validation: the seed's Figure 2",
        "",
        mode_line,
        "",
        "Generated by `houle_tools.validation.wave_flume` from `wave-analysis.json` of each run "
        "(docs/validation/wave-flume.md). h = 0.305 m, a = 0.02 m. L_s: phase slope along the "
        "flume (+- its standard error); L_x: zero crossings of eta(x) rebuilt from the gauges "
        "(mean +- std over the profiles). Paper: the seed's Figure 2 (scheme.md 5).",
        "",
        "| f (Hz) | L_s (m) | L_x (m) | L_t (m) | L_t3 (m) | (L_s-L_t)/L_t | (L_s-L_t3)/L_t3 "
        "| a/L_s | a_meas/a | vs L_t3(a_meas) | decay (1/m) | K_r MF | K_r GS |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r['f']:.2f} | {fmt_num(r['L_s'])} +- {fmt_num(r['L_s_err'])} | "
            f"{fmt_num(r['L_x'])} +- {fmt_num(r['L_x_std'])} | {r['L_t']:.4f} | {r['L_t3']:.4f} | "
            f"{fmt_pct(r['err_t'])} | {fmt_pct(r['err_t3'])} | {fmt_num(r['a_over_L'], '.3f')} | "
            f"{fmt_num(r['amp_ratio'], '.3f')} | {fmt_pct(r['err_t3m'])} | {fmt_num(r['decay'], '.4f')} | "
            f"{fmt_num(r['kr_mf'], '.3f')}{r['kr_tag']} | {fmt_num(r['kr_gs'], '.3f')}{r['kr_tag']} |")
    lines += [
        "",
        "a_meas/a: mean fitted amplitude of the used gauges over the target 0.02 m; vs L_t3(a_meas): "
        "(L_s - L_t3) / L_t3 with the third-order wavelength at the measured amplitude; decay: rate "
        "of the exponential fit of the amplitude along the used gauges; K_r: Mansard & Funke "
        "(least squares over the gauges of the wavelength before the damping zone) and the median "
        "of Goda & Suzuki over the pairs with 0.05 < dl/L < 0.45.",
        "",
        "`*`: no steady reflected window in the record (quick mode): the value is the pre-reflection "
        "noise floor of the method, not the absorber's reflection.",
        "",
        "The paper (seed's Figure 2):",
        "",
        "| f (Hz) | L_s (m) | L_t (m) | L_t3 (m) | (L_s-L_t)/L_t | (L_s-L_t3)/L_t3 | a/L_s |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        p = PAPER.get(round(r["f"], 2))
        if p:
            lines.append(f"| {r['f']:.2f} | {p[0]:.3f} | {p[1]:.3f} | {p[2]:.3f} | "
                         f"{100 * p[3]:+.1f} % | {100 * p[4]:+.1f} % | {p[5]:.3f} |")
    lines += ["", "Side by side, |L_s - L_t3| / L_t3 (the paper compares with third order):", "",
              "| f (Hz) | paper | houle |", "|---|---|---|"]
    for r in rows:
        p = PAPER.get(round(r["f"], 2))
        if p and r["err_t3"] is not None:
            lines.append(f"| {r['f']:.2f} | {100 * abs(p[4]):.1f} % | {100 * abs(r['err_t3']):.1f} % |")
    (out / "table.md").write_text("\n".join(lines) + "\n")


def read_gauges(run_dir):
    """The gauge names, the times and the elevations (rows x gauges) of a run's gauges.csv."""
    gauges = read_csv(run_dir / "gauges.csv")
    names = gauges.names[1:]
    return names, gauges["time"], gauges.matrix(names)


def plots(results, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    # 1. Free surface at a few gauges vs time, with their steady incident windows.
    for res in results:
        names, t, eta = read_gauges(res["run_dir"])
        a = res["analysis"]
        used = [g for g in a["gauges"] if g["used"]]
        pick = [used[0], used[len(used) // 2], used[-1]] if len(used) >= 3 else used
        fig, axes = plt.subplots(len(pick) + 1, 1, figsize=(9, 2.0 * (len(pick) + 1)), sharex=True)
        for ax, g in zip(axes, pick):
            j = names.index(g["name"])
            ax.plot(t, eta[:, j] - eta[0, j], lw=0.8)
            w = g["incident_fit"]
            ax.axvspan(w["t_begin"], w["t_end"], color="tab:green", alpha=0.15,
                       label="fitted window")
            ax.set_ylabel("eta - eta(0) (m)", fontsize=8)
            ax.set_title(f"{g['name']}, x = {g['x']:.3f} m = {g['x'] / a['theory']['L_t']:.2f} L",
                         fontsize=9)
            ax.axhline(0, color="k", lw=0.4)
        axes[0].legend(fontsize=8, loc="upper left")
        # Last panel: a space-time view of all gauges.
        ax = axes[-1]
        xs = [g["x"] for g in a["gauges"]]
        ax.pcolormesh(t, xs, (eta - eta[0]).T, shading="nearest", cmap="RdBu_r",
                      vmin=-2 * AMPLITUDE, vmax=2 * AMPLITUDE)
        ax.axhline(a["input"]["damping_start"], color="k", lw=0.8, ls="--")
        ax.set_ylabel("x (m)")
        ax.set_xlabel("t (s)")
        ax.set_title("all gauges (damping zone above the dashed line)", fontsize=9)
        fig.suptitle(f"f = {res['f']} Hz: free surface at the gauges ({res['mode']})")
        fig.tight_layout()
        fig.savefig(out / f"gauges_f{res['f']:.2f}.png", dpi=110)
        plt.close(fig)

    # 2. Amplitude along the flume.
    fig, ax = plt.subplots(figsize=(8, 4))
    for res in results:
        a = res["analysis"]
        L = a["theory"]["L_t"]
        pts = [(g["x"] / L, g["incident_fit"]["amplitude"] / AMPLITUDE, g["used"])
               for g in a["gauges"] if g["incident_fit"]]
        line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=3,
                        label=f"{res['f']} Hz")
        # Gauges without a steady window (in the zone, near the paddle): amplitude over the
        # last periods of the record, for the shape only.
        names, t, eta = read_gauges(res["run_dir"])
        T = 1 / res["f"]
        sel = t >= t[-1] - 2 * T
        xz, az = [], []
        for g in a["gauges"]:
            if g["used"]:
                continue
            j = names.index(g["name"])
            e = eta[sel, j]
            if np.all(np.isfinite(e)):
                xz.append(g["x"] / L)
                az.append(0.5 * (e.max() - e.min()) / AMPLITUDE)
        ax.plot(xz, az, "x", color=line.get_color(), ms=4)
        dec = a["amplitude"]["decay"]
        if dec:
            xx = np.linspace(min(p[0] for p in pts), max(p[0] for p in pts), 50)
            ax.plot(xx, dec["a0"] * np.exp(-dec["rate_per_m"] * xx * L) / AMPLITUDE, "--",
                    color=line.get_color(), lw=0.8)
        ax.axvline(a["input"]["damping_start"] / L, color=line.get_color(), lw=0.6, ls=":")
    ax.set_xlabel("x / L_t")
    ax.set_ylabel("amplitude / a")
    ax.set_title("Amplitude along the flume (o: fitted steady window, x: (max-min)/2 over the "
                 "last 2 T; dotted: damping start; dashed: exponential fit)", fontsize=8)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "amplitude_along_flume.png", dpi=110)
    plt.close(fig)

    # 3. L_s vs f against both theories and the paper.
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ff = np.linspace(1.2, 2.05, 60)
    Lt = [2 * math.pi / linear_k(2 * math.pi * f, DEPTH) for f in ff]
    ax.plot(ff, Lt, "k-", lw=1, label="linear")
    L3 = [stokes3_L(1 / f, DEPTH, AMPLITUDE) for f in ff]
    ax.plot(ff, L3, "k--", lw=1, label="Stokes 3rd order (a = 0.02 m)")
    ax.plot(list(PAPER), [p[0] for p in PAPER.values()], "s", mfc="none", color="tab:red",
            label="paper (seed's Fig. 2)")
    fs = [r["f"] for r in results]
    ax.errorbar(fs, [r["row"]["L_s"] for r in results],
                yerr=[r["row"]["L_s_err"] or 0 for r in results], fmt="o", color="tab:blue",
                label="houle, phase slope")
    ax.plot(fs, [r["row"]["L_x"] for r in results], "^", color="tab:green", mfc="none",
            label="houle, zero crossings")
    ax.set_xlabel("f (Hz)")
    ax.set_ylabel("wavelength (m)")
    ax.set_title(f"Wavelength vs frequency, h = 0.305 m ({results[0]['mode']})", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "wavelength_vs_frequency.png", dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="dx = 0.025 m, incident window only")
    p.add_argument("--reflection-check", action="store_true",
                   help="dx = 0.025 m, 1.25 Hz, a 2 L working section, run past the reflected "
                        "window: K_r of the damping zone below 5 %%")
    p.add_argument("--houle", default=str(ROOT / "build" / "houle"))
    p.add_argument("--freqs", type=float, nargs="+", default=None,
                   help=f"frequencies (default {FREQS}, quick {QUICK_FREQS}, reflection check "
                        f"{REFLECTION_FREQS})")
    p.add_argument("--threads", type=int, default=0, help="OpenMP threads (default: all cores)")
    p.add_argument("--dx", type=float, default=None, help="override the resolution")
    p.add_argument("--out", default=None,
                   help="results folder (default results/wave-flume[/quick|/reflection-check])")
    p.add_argument("--analyze-only", action="store_true", help="re-analyse existing runs")
    p.add_argument("--mpi", type=int, default=0, metavar="N",
                   help="run houle on N processes (mpirun --oversubscribe --bind-to none -np N)")
    add_mpiexec_option(p)
    p.add_argument("--compare-with", default=None, metavar="DIR",
                   help="compare the table with DIR/summary.json (e.g. the serial quick run's)")
    p.add_argument("--compare-tolerance", type=float, default=5e-3,
                   help="largest difference allowed, relative to the figure (default 5e-3)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="extra case override passed to houle run, e.g. 'scheme.flux_jump=\"linear\"'")
    args = p.parse_args()

    if args.quick and args.reflection_check:
        p.error("--quick and --reflection-check are two modes: give one")
    kind = "quick" if args.quick else "reflection" if args.reflection_check else "full"
    flag = dict(quick=" --quick", reflection=" --reflection-check", full="")[kind]
    if args.freqs is None:
        args.freqs = dict(quick=QUICK_FREQS, reflection=REFLECTION_FREQS, full=FREQS)[kind]
    if args.mpi:
        allow_root(os.environ)
    dx = args.dx or (0.0125 if kind == "full" else 0.025)
    mode = (dict(quick="quick", reflection="reflection check", full="full")[kind] + f", dx = {dx} m"
            + "".join(f", {s}" for s in args.set))
    if args.mpi:
        mode += f", {args.mpi} processes"
    folder = dict(quick="quick", reflection="reflection-check", full="")[kind]
    out = Path(args.out) if args.out else ROOT / "results" / "wave-flume" / folder
    out = out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    houle = str(Path(args.houle).resolve())
    base_text = BASE_CASE.read_text()
    i_paddle, i_end = wall_indices(base_text)

    previous = {}
    if args.analyze_only and (out / "summary.json").exists():
        previous = {r["f"]: r.get("run_seconds") for r in json.loads((out / "summary.json").read_text())}
    results = []
    t_all = time.time()
    for f in args.freqs:
        lay = layout(f, dx, kind)
        tag = f"f{f:.2f}"
        case = out / "cases" / f"flume_{tag}.toml"
        run_dir = out / "runs" / tag
        write_case(lay, case)
        sets = [
            f"simulation.dx={dx}",
            f"simulation.t_end={lay['t_end']}",
            f"fluid.0.max=[{lay['x_e']},{DEPTH}]",
            f"wall.{i_end}.point=[{lay['x_e']},0.0]",
            f"wall.{i_paddle}.motion.period={lay['T']!r}",
            f"wall.{i_paddle}.motion.amplitude={AMPLITUDE}",
            f"wall.{i_paddle}.motion.ramp_periods={RAMP_PERIODS}",
            f"damping.0.start={lay['x_d']:.5f}",
            f"damping.0.length={lay['x_e'] - lay['x_d']:.5f}",
            f"output.interval={max(1.0, round(lay['t_end'] / 5, 1))}",
            "output.gauge_interval=0.01",
        ] + args.set
        cmd = [houle, "run", str(case), "--out", str(run_dir),
               *rerun_args(*RUN_FILES)]
        if args.mpi:
            cmd = mpirun(args.mpiexec, args.mpi, bind_to_none=True) + cmd
        if args.threads:
            cmd += ["--threads", str(args.threads)]
        for s in sets:
            cmd += ["--set", s]
        t0 = time.time()
        if not args.analyze_only:
            clear_legacy_run(run_dir, *RUN_FILES)
            run_dir.mkdir(parents=True, exist_ok=True)
            (run_dir / "command.txt").write_text(" ".join(cmd) + "\n")
            print(f"[{tag}] L = {lay['L']:.4f} m, flume {lay['x_e']:.3f} m (damping from "
                  f"{lay['x_d']:.3f} m), {len(lay['gauges'])} gauges, t_end = {lay['t_end']} s, "
                  f"dx = {dx} m", flush=True)
            run_logged(cmd, run_dir / "run.log")
        t_run = time.time() - t0
        acmd = [houle, "analyze-waves", str(run_dir), "--period", repr(lay["T"]), "--depth",
                str(DEPTH), "--amplitude", str(AMPLITUDE)]
        run_logged(acmd, run_dir / "analyze.log")
        print((run_dir / "analyze.log").read_text().split("\n", 1)[1], end="", flush=True)
        a = json.loads((run_dir / "wave-analysis.json").read_text())
        wl, th = a["wavelength"], a["theory"]
        kr_mf, kr_gs, kr_tag = kr_of(a["reflection"])
        dec = a["amplitude"]["decay"]
        ps = wl["phase_slope"] or {}
        row = dict(f=f, L_s=wl["L_s"], L_s_err=ps.get("L_stderr"), L_x=wl["crossings"]["L_mean"],
                   L_x_std=wl["crossings"]["L_stddev"], L_t=th["L_t"], L_t3=th["L_t3"],
                   err_t=wl["rel_error_linear"], err_t3=wl["rel_error_stokes3"],
                   err_t3m=wl.get("rel_error_stokes3_measured_amplitude"),
                   a_over_L=wl["a_over_L_s"], amp_ratio=a["amplitude"]["mean_over_target"],
                   decay=dec["rate_per_m"] if dec else None, kr_mf=kr_mf, kr_gs=kr_gs,
                   kr_tag=kr_tag)
        rj = {}
        if (run_dir / "run.json").exists():
            rj = json.loads((run_dir / "run.json").read_text())
        results.append(dict(f=f, mode=mode, run_dir=run_dir, analysis=a, row=row, layout=lay,
                            run_seconds=previous.get(f) if args.analyze_only else t_run, run_json=rj))
        print(f"[{tag}] run {t_run:.0f} s", flush=True)

    mode_line = (f"Mode: **{mode}**, ramp {RAMP_PERIODS:g} periods, flume scaled with L "
                 f"(damping from 2 h + {WORKING_WAVELENGTHS[kind]:g} L, one L long), gauges every "
                 f"L/8. Run by `PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume{flag}"
                 f"{f' --mpi {args.mpi}' if args.mpi else ''}`"
                 f" on {time.strftime('%Y-%m-%d')}.")
    write_table([r["row"] for r in results], out, mode_line)
    summary = [dict(f=r["f"], mode=r["mode"], layout=r["layout"], row=r["row"],
                    run_seconds=r["run_seconds"],
                    wall_seconds_houle=r["run_json"].get("wall_time"),
                    threads=r["run_json"].get("threads"),
                    fluid_particles=r["run_json"].get("particles", {}).get("fluid"),
                    run_dir=str(r["run_dir"].relative_to(ROOT)) if r["run_dir"].is_relative_to(ROOT)
                    else str(r["run_dir"])) for r in results]
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    plots(results, out)
    print(f"table: {out / 'table.md'}; figures: {out}/*.png; {time.time() - t_all:.0f} s in all")
    if args.compare_with:
        compare_tables([r["row"] for r in results], Path(args.compare_with), args.compare_tolerance)
    targets = dict(quick=TARGETS_QUICK, reflection=TARGETS_REFLECTION, full=TARGETS_FULL)[kind]
    print(f"targets ({mode}):")
    made, misses = check_targets([r["row"] for r in results], targets)
    if misses:
        print(f"{len(misses)} of {made} target(s) missed: " + "; ".join(misses))
        sys.exit(1)
    if made == 0:
        sys.exit("no target was checked")
    print(f"all {made} targets met")


if __name__ == "__main__":
    main()
