#!/usr/bin/env python3
"""Resolution study of the full wave-flume validation (docs/validation/wave-flume.md).

Reads the summary.json that `houle_tools.validation.wave_flume --dx DX --out DIR` wrote for each resolution
and writes, into the output folder, table.md (every frequency's errors at every resolution, with
the observed order of convergence between the finest two) and errors_vs_dx.png.

    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume_resolution \\
        results/wave-flume/resolution/full-dx0.025 results/wave-flume/resolution/full-dx0.0177 \\
        results/wave-flume --out results/wave-flume/resolution

The runs themselves (about 5, 15 and 40 minutes of two cores):

    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume --dx 0.025 --out results/wave-flume/resolution/full-dx0.025
    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume --dx 0.0177 --out results/wave-flume/resolution/full-dx0.0177
    PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume                     # dx = 0.0125 m, results/wave-flume
"""
import argparse
import json
import math
import sys
from pathlib import Path

H = 0.305  # still-water depth (m), scheme.md 5


def load(folder):
    rows = json.loads((Path(folder) / "summary.json").read_text())
    if not rows:
        sys.exit(f"error: {folder}/summary.json holds no run")
    return rows[0]["layout"]["dx"], {r["f"]: r["row"] for r in rows}


def decay_per_wavelength(row):
    return 1.0 - math.exp(-row["decay"] * row["L_s"])


def order(e_coarse, e_fine, ratio):
    """Observed order p of |e| ~ dx^p between two resolutions dx ratio apart."""
    if e_coarse == 0 or e_fine == 0 or (e_coarse > 0) != (e_fine > 0):
        return None
    return math.log(abs(e_coarse) / abs(e_fine)) / math.log(ratio)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folders", nargs="+", help="results folders of houle_tools.validation.wave_flume")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    levels = sorted((load(f) + (f,) for f in args.folders), key=lambda x: -x[0])
    freqs = sorted(set.intersection(*(set(rows) for _, rows, _ in levels)))
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    quantities = [
        ("(L_s - L_t3(a_meas)) / L_t3(a_meas)", lambda r: r["err_t3m"], "{:+.1%}"),
        ("(L_s - L_t3) / L_t3, nominal a", lambda r: r["err_t3"], "{:+.1%}"),
        ("1 - a_meas / a", lambda r: 1.0 - r["amp_ratio"], "{:.1%}"),
        ("height decay per wavelength", decay_per_wavelength, "{:.1%}"),
        ("K_r (Mansard & Funke)", lambda r: r["kr_mf"], "{:.3f}"),
    ]
    dxs = [dx for dx, _, _ in levels]
    lines = ["# Wave flume: the full validation at three resolutions\n",
             "Made by `PYTHONPATH=python /usr/bin/python3 -m houle_tools.validation.wave_flume_resolution "
             + " ".join(f for _, _, f in levels) + f" --out {args.out}` from the runs of "
             "`houle_tools.validation.wave_flume --dx DX` (docs/validation/wave-flume.md). h = 0.305 m, "
             "a = 0.02 m. Order: observed order of convergence p (|error| ~ dx^p) between the "
             "finest two resolutions.\n"]
    header = ("| quantity | f (Hz) | " + " | ".join(f"dx = {dx:g} m (h/dx = {H / dx:.1f})"
                                                  for dx in dxs) + " | order |")
    lines += [header, "|---|---|" + "---|" * len(dxs) + "---|"]
    for name, get, fmt in quantities:
        for f in freqs:
            vals = [get(rows[f]) for _, rows, _ in levels]
            p = order(vals[-2], vals[-1], dxs[-2] / dxs[-1]) if len(vals) > 1 else None
            lines.append(f"| {name} | {f:.2f} | " + " | ".join(fmt.format(v) for v in vals)
                         + f" | {'-' if p is None else f'{p:.1f}'} |")
    (out / "table.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker  # noqa: F401 (matplotlib.ticker.NullFormatter below)
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4))
    for ax, (name, get, _) in zip(axes, [quantities[0], quantities[2], quantities[3]]):
        for f in freqs:
            ax.loglog(dxs, [max(abs(get(rows[f])), 1e-4) for _, rows, _ in levels], "o-",
                      label=f"{f:.2f} Hz")
        ax.set_xticks(dxs)
        ax.set_xticklabels([f"{dx:g}" for dx in dxs])
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.set_xlabel("dx (m)")
        ax.set_title(name, fontsize=9)
        ax.grid(True, which="both", lw=0.3)
    axes[0].legend(fontsize=7)
    axes[0].set_ylabel("|error|")
    fig.tight_layout()
    fig.savefig(out / "errors_vs_dx.png", dpi=110)
    print(f"wrote {out / 'table.md'} and {out / 'errors_vs_dx.png'}")


if __name__ == "__main__":
    main()
