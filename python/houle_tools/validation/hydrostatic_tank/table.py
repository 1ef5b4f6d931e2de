"""Table of the still-tank experiments written by validation/hydrostatic-tank/run.sh: pressures
against rho0 g d, the largest speed against sqrt(g H) at several times, and the growth of the
total energy.
Usage: PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.hydrostatic_tank.table OUT"""
import sys
from pathlib import Path

import numpy as np

from houle_tools.csv_reader import read_csv
from houle_tools.wave_theory import G

H, RHO0 = 0.3, 1000.0
RUNS = ["default", "linear", "no_flux", "plain_jump", "no_ghost_hydrostatic", "half_dt", "closed_box"]


def main():
    out = Path(sys.argv[1])
    print("| run | p_bottom vs rho0 g d at 7 s | p_mid | max abs(u)/sqrt(gH) at 2, 4, 7 s | worst | total energy growth |")
    print("|---|---|---|---|---|---|")
    for run in RUNS:
        d = out / run
        if not (d / "diagnostics.csv").exists():
            continue
        diag = read_csv(d / "diagnostics.csv")
        probes = read_csv(d / "probes.csv")
        e = diag["total_energy"]
        c = np.sqrt(G * H)
        speeds = [diag["max_speed"][min(np.searchsorted(diag["time"], t), diag.rows - 1)] / c for t in (2, 4, 7)]
        pb = probes["bottom_centre"][-1] / (RHO0 * G * H) - 1
        pm = probes["mid_depth"][-1] / (RHO0 * G * H / 2) - 1
        print(f"| {run} | {100 * pb:+.2f} % | {100 * pm:+.2f} % | "
              + ", ".join(f"{100 * s:.2f} %" for s in speeds)
              + f" | {100 * diag['max_speed'].max() / c:.2f} % | {(e.max() - e[0]) / e[0]:+.1e} |")


if __name__ == "__main__":
    main()
