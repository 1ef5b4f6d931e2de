#!/usr/bin/env python3
"""The time integrators against their CFL number (docs/performance.md, "Time integrators"): the
still tank and the dam break with the low-dissipation preset, each integrator at several
`simulation.cfl`, one thread, one table row per run.

    PYTHONPATH=python /usr/bin/python3 -m houle_tools.bench.integrators [--houle build/houle]
        [--out results/integrators] [--jobs 2] [--quick] [--reuse]

Per run: whether it finished (a blow-up is a failed run: houle stops it and says so), its steps
and right-hand sides, its wall time (runs alternate A/B on a shared machine: compare times of one
sitting only), the health verdict and its figures, and the case's answer:
  - still tank (cases/hydrostatic_tank_2d.toml, H/dx = 15, 5 s = t sqrt(g/H) 28.6): the largest
    speed at the end over sqrt(gH), the largest density error;
  - dam break (cases/dam_break_2d.toml at dx = 0.015 m, H/dx = 20, to 0.6 s: the first impact):
    the 1 ms filtered peak of the 3 mm wall probe in rho g H and the time the front reaches the
    downstream wall (the 3 mm probe's first wet sample) in units of sqrt(H/g).
--quick: fewer CFL numbers and 2 s of still tank.
"""
import argparse
import concurrent.futures as futures
import json
import math
import subprocess
import sys
from pathlib import Path

from houle_tools import ROOT
from houle_tools.csv_reader import read_csv

G, RHO, H = 9.81, 1000.0, 0.3
PRESET = 'scheme.preset="low-dissipation"'


def run(houle, out, case, sets, reuse=False):
    out.mkdir(parents=True, exist_ok=True)
    cmd = [houle, "run", str(ROOT / "cases" / case), "--threads", "1", "--out", str(out / "run"),
           "--overwrite"]
    for s in sets:
        cmd += ["--set", s]
    line = " ".join(cmd) + "\n"
    if reuse and (out / "run" / "run.json").exists() and (out / "command.txt").exists() \
            and (out / "command.txt").read_text() == line:
        return 0
    (out / "command.txt").write_text(line)
    with open(out / "run.log", "w") as log:
        rc = subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode
    return rc


def figures(out, kind):
    j = json.loads((out / "run" / "run.json").read_text())
    row = {"status": j.get("status"), "steps": j.get("steps"), "rhs": j.get("rhs_evaluations"),
           "wall": j.get("wall_time"), "verdict": j.get("health", {}).get("verdict", "-")}
    fig = j.get("health", {}).get("figures", {})
    row["density_error"] = fig.get("max_density_error", {}).get("value", math.nan)
    row["energy_created"] = fig.get("energy_created", {}).get("value", math.nan)
    d = read_csv(out / "run" / "diagnostics.csv")
    if kind == "tank":
        row["answer"] = f"{d['max_speed'][-1] / math.sqrt(G * H):.4f}"
    else:
        p = read_csv(out / "run" / "probes.csv")
        f = p["wall_3mm_filtered"]
        wet = [t for t, v in zip(p["time"], p["wall_3mm"]) if v > 0]
        arrival = wet[0] / math.sqrt(H / G) if wet else math.nan
        row["answer"] = f"{max(f) / (RHO * G * H):.2f} / {arrival:.3f}"
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--houle", default=str(ROOT / "build" / "houle"))
    ap.add_argument("--out", default=str(ROOT / "results" / "integrators"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the runs whose folder holds a finished run of the same command")
    a = ap.parse_args()
    out = Path(a.out)
    cfls = {"rk3": [0.3, 0.6, 0.9, 1.0], "kdk": [0.3, 0.4, 0.45, 0.5, 0.6, 0.75]}
    if a.quick:
        cfls = {"rk3": [0.3], "kdk": [0.3, 0.6]}
    tank_end = "2.0" if a.quick else "5.0"
    jobs = []
    for integ, cs in cfls.items():
        for c in cs:
            common = [PRESET, f'simulation.integrator="{integ}"', f"simulation.cfl={c}"]
            jobs.append(("tank", integ, c, "hydrostatic_tank_2d.toml",
                         common + [f"simulation.t_end={tank_end}", "output.interval=1.0"]))
            jobs.append(("dam", integ, c, "dam_break_2d.toml",
                         common + ["simulation.dx=0.015", "simulation.t_end=0.6",
                                   "output.interval=0.3"]))
    results = {}
    with futures.ThreadPoolExecutor(a.jobs) as pool:
        todo = {pool.submit(run, a.houle, out / f"{k}-{i}-cfl{c}", case, sets, a.reuse): (k, i, c)
                for k, i, c, case, sets in jobs}
        for f in futures.as_completed(todo):
            k, i, c = todo[f]
            results[(k, i, c)] = f.result()
    lines = []
    for kind, title, answer in (("tank", "Still tank, H/dx = 15, to " + tank_end + " s",
                                 "max |u| / sqrt(gH) at the end"),
                                ("dam", "Dam break, H/dx = 20, to 0.6 s",
                                 "3 mm filtered peak (rho g H) / arrival t sqrt(g/H)")):
        lines += [f"### {title}", "",
                  f"| integrator | cfl | status | steps | right-hand sides | wall s | verdict | "
                  f"max density error | energy created | {answer} |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for integ, cs in cfls.items():
            for c in cs:
                d = out / f"{kind}-{integ}-cfl{c}"
                try:
                    r = figures(d, kind)
                except (OSError, KeyError, ValueError) as e:
                    lines.append(f"| {integ} | {c} | no result ({type(e).__name__}) | | | | | | | |")
                    continue
                if r["status"] == "failed":
                    r["answer"] = "-"
                lines.append(f"| {integ} | {c} | {r['status']} | {r['steps']} | {r['rhs']} | "
                             f"{r['wall']:.1f} | {r['verdict']} | {r['density_error']:.4f} | "
                             f"{r['energy_created']:.3g} | {r['answer']} |")
        lines.append("")
    text = "\n".join(lines)
    (out / "table.md").write_text(text + "\n")
    print(text)
    print(f"table: {out / 'table.md'}")


if __name__ == "__main__":
    sys.exit(main())
