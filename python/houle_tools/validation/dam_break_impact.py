#!/usr/bin/python3
"""Dam-break impact on the downstream wall (cases/dam_break_2d.toml, the geometry of Lobovsky et
al. 2014, H = 0.3 m): are the wall pressure peaks physical or acoustic? The scheme issue's test:
the first-impact peak of the 1-ms-filtered probes (3, 15, 30 and 80 mm above the floor, 4 mm
sensing faces) changes by less than 15 % when c0 is doubled and between two resolutions, and the
quasi-steady wall pressure after the impact is unchanged by the filter.

For every resolution dx and every sound-speed factor F (c0 = F sqrt(g H)) the driver runs
`houle run cases/dam_break_2d.toml --set simulation.dx=DX --set simulation.c0_factor=F
--set simulation.t_end=T` with the scheme settings given by --set, then reads probes.csv and
run.json:
  * arrival: the first t sqrt(g/H) at which the raw 3 mm probe reads 0.05 rho g H (Lobovsky et
    al.: 2.46);
  * first-impact peak of each probe: the largest filtered reading (and, for the 3 mm probe, the
    largest raw one) from the arrival to t sqrt(g/H) = PEAK_END (before the run-up jet falls back);
  * quasi-steady pressure: the mean over t sqrt(g/H) in QUASI_STEADY of the raw and of the filtered
    3 mm probe, whose ratio should be 1;
  * the energy check of run.json (the scheme created no energy) and the wall crossings.
Pressures are in rho g H. Then table.md (one row per run, and the c0 and resolution ratios of the
filtered peaks) and summary.json in the results folder.

    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.dam_break_impact --out DIR \\
        [--dx 0.0075 0.005] [--c0-factors 14.14 28.28] [--set 'scheme.preset="low-dissipation"']

Options: --houle PATH, --threads N, --t-end T (s, default 0.8), --reuse (keep a run whose run.json
exists), --out DIR (results and runs/).
"""

import argparse
import json
import math
from pathlib import Path

import numpy as np

from houle_tools import ROOT
from houle_tools.csv_reader import read_csv
from houle_tools.runner import rerun_args, run_logged

H, G, RHO0 = 0.3, 9.81, 1000.0
PROBES = ["wall_3mm", "wall_15mm", "wall_30mm", "wall_80mm"]
ARRIVAL_LEVEL = 0.05  # rho g H
PEAK_END = 3.6  # t sqrt(g/H): the first impact and the run-up, before the jet falls back
QUASI_STEADY = (3.6, 4.4)  # t sqrt(g/H)


def run_one(houle, out, dx, c0_factor, t_end, settings, threads, reuse):
    run_dir = out / "runs" / f"dx{dx:g}_c0{c0_factor:g}"
    if reuse and (run_dir / "run.json").exists():
        return run_dir
    run_dir.mkdir(parents=True, exist_ok=True)
    cmd = [houle, "run", ROOT / "cases" / "dam_break_2d.toml", "--out", run_dir, "--threads",
           threads, "--set", f"simulation.dx={dx}", "--set", f"simulation.c0_factor={c0_factor}",
           "--set", f"simulation.t_end={t_end}", "--set", "output.interval=0.1",
           *[a for s in settings for a in ("--set", s)], *rerun_args("log.txt")]
    run_logged(cmd, run_dir / "log.txt", env={"OMP_NUM_THREADS": str(threads),
                                               "OMP_WAIT_POLICY": "passive", "PATH": "/usr/bin:/bin"})
    return run_dir


def analyse(run_dir):
    probes = read_csv(run_dir / "probes.csv")
    run = json.loads((run_dir / "run.json").read_text())
    scale = RHO0 * G * H
    ts = probes["time"] * math.sqrt(G / H)
    raw3 = probes["wall_3mm"] / scale
    wet = np.nonzero(raw3 >= ARRIVAL_LEVEL)[0]
    arrival = float(ts[wet[0]]) if wet.size else math.nan
    window = (ts >= arrival) & (ts <= PEAK_END)
    peaks = {p: float(np.max(probes[p + "_filtered"][window]) / scale) if window.any() else math.nan
             for p in PROBES}
    steady = (ts >= QUASI_STEADY[0]) & (ts <= QUASI_STEADY[1])
    steady_raw = float(np.mean(raw3[steady])) if steady.any() else math.nan
    steady_filtered = float(np.mean(probes["wall_3mm_filtered"][steady]) / scale) if steady.any() \
        else math.nan
    energy = run["energy"]
    return {
        "arrival": arrival,
        "peaks_filtered": peaks,
        "peak_raw_3mm": float(np.max(raw3[window])) if window.any() else math.nan,
        "quasi_steady_raw_3mm": steady_raw,
        "quasi_steady_filtered_3mm": steady_filtered,
        "creates_energy": bool(energy["creates_energy"]),
        "scheme_change": energy["scheme_change"],
        "scheme_change_max": energy["scheme_change_max"],
        "allowance": energy["allowance"],
        "wall_crossings": run["wall_crossings"]["total"],
        "particles": run["particles"]["fluid"],
        "steps": run["steps"],
        "wall_time": run["wall_time"],
    }


def table(rows, settings):
    lines = [f"Scheme settings: {' '.join(settings) if settings else 'the defaults'}", "",
             "| dx (m) | H/dx | c0 / sqrt(gH) | arrival t sqrt(g/H) | peak 3 mm | 15 mm | 30 mm | "
             "80 mm | raw peak 3 mm | quasi-steady 3 mm raw / filtered | energy created | "
             "wall crossings |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        a = r["analysis"]
        p = a["peaks_filtered"]
        lines.append(
            f"| {r['dx']:g} | {H / r['dx']:.0f} | {r['c0_factor']:g} | {a['arrival']:.3f} | "
            f"{p['wall_3mm']:.2f} | {p['wall_15mm']:.2f} | {p['wall_30mm']:.2f} | "
            f"{p['wall_80mm']:.2f} | {a['peak_raw_3mm']:.2f} | "
            f"{a['quasi_steady_raw_3mm']:.3f} / {a['quasi_steady_filtered_3mm']:.3f} | "
            f"{'yes' if a['creates_energy'] else 'no'} | {a['wall_crossings']} |")
    lines += ["", "Ratios of the filtered first-impact peaks (target: within 15 % of 1):", "",
              "| pair | 3 mm | 15 mm | 30 mm | 80 mm |", "|---|---|---|---|---|"]
    by = {(r["dx"], r["c0_factor"]): r["analysis"]["peaks_filtered"] for r in rows}
    dxs = sorted({r["dx"] for r in rows}, reverse=True)
    cs = sorted({r["c0_factor"] for r in rows})
    for dx in dxs:
        for c in cs[1:]:
            a, b = by[(dx, cs[0])], by[(dx, c)]
            lines.append(f"| dx {dx:g}: c0 x {c / cs[0]:.2f} | " +
                         " | ".join(f"{b[p] / a[p]:.3f}" for p in PROBES) + " |")
    for c in cs:
        for dx in dxs[1:]:
            a, b = by[(dxs[0], c)], by[(dx, c)]
            lines.append(f"| c0 {c:g}: H/dx {H / dxs[0]:.0f} -> {H / dx:.0f} | " +
                         " | ".join(f"{b[p] / a[p]:.3f}" for p in PROBES) + " |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--houle", default=str(ROOT / "build" / "houle"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--dx", type=float, nargs="+", default=[0.0075, 0.005])
    ap.add_argument("--c0-factors", type=float, nargs="+", default=[14.14, 28.28])
    ap.add_argument("--t-end", type=float, default=0.8)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--reuse", action="store_true")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for dx in args.dx:
        for c in args.c0_factors:
            run_dir = run_one(args.houle, out, dx, c, args.t_end, args.set, args.threads, args.reuse)
            rows.append({"dx": dx, "c0_factor": c, "run": str(run_dir.relative_to(out)),
                         "analysis": analyse(run_dir)})
            print(f"dx {dx:g}, c0 {c:g}: {json.dumps(rows[-1]['analysis'])}", flush=True)
    (out / "table.md").write_text(table(rows, args.set))
    (out / "summary.json").write_text(json.dumps({"settings": args.set, "rows": rows}, indent=1) + "\n")
    print((out / "table.md").read_text())


if __name__ == "__main__":
    main()
