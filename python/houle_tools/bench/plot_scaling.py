#!/usr/bin/env python3
"""Cost per particle-step against the number of particles, from the StepScaling benchmarks:

    HOULE_BENCH_SCALING=1 OMP_NUM_THREADS=1 build/houle_bench --benchmark_filter=StepScaling \\
        --benchmark_out=results/performance/scaling.json --benchmark_out_format=json
    PYTHONPATH=python /usr/bin/python3 -m houle_tools.bench.plot_scaling results/performance/scaling.json results/performance/scaling.png

Prints a Markdown table (particles, neighbours, CPU and wall microseconds per particle-step) and
writes the plot. The CPU time is the benchmark thread's (with one OpenMP thread: the whole work),
the steadier figure on a shared machine.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    src, png = sys.argv[1], sys.argv[2]
    with open(src) as f:
        data = json.load(f)
    rows = {2: [], 3: []}
    for b in data["benchmarks"]:
        name = b["name"]
        if "StepScaling" not in name or b.get("run_type") == "aggregate":
            continue
        dim = 2 if "2D" in name else 3
        n = b["particles"]
        scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        cpu = b["cpu_time"] * scale / n * 1e6
        wall = b["real_time"] * scale / n * 1e6
        rows[dim].append((n, b["neighbours_per_particle"], cpu, wall, b["bytes_per_particle"]))
    print("| dimension | particles | neighbours / particle | CPU us / particle-step | wall us / particle-step | bytes / particle |")
    print("|---|---|---|---|---|---|")
    for dim in (2, 3):
        for n, nb, cpu, wall, by in sorted(rows[dim]):
            print(f"| {dim}D | {n:.0f} | {nb:.1f} | {cpu:.3f} | {wall:.3f} | {by:.0f} |")
    fig, ax = plt.subplots(figsize=(6, 4))
    for dim, mark in ((2, "o-"), (3, "s-")):
        r = sorted(rows[dim])
        if r:
            ax.plot([x[0] for x in r], [x[2] for x in r], mark, label=f"{dim}D (CPU time)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("fluid particles")
    ax.set_ylabel("CPU microseconds per particle-step (1 thread)")
    ax.set_title("houle: cost per particle-step (SSP-RK3, 3 RHS per step)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    main()
