#!/usr/bin/python3
"""Parallel-efficiency model of houle's slab decomposition (docs/performance.md, "Efficiency
model"), from the figures houle_tools.bench.mpi_scaling measured on this machine and stated interconnect
assumptions: per-step time of one process = compute (own particles, plus a small cost per halo
particle) x load imbalance + halo exchanges (latency per message, bytes / bandwidth) + the
global time-step reduction. Predicts the efficiency of a 3D flume of 10^8 particles on 64 and
1024 processes, with slabs (as now) and with a 2D grid of subdomains, with the all-to-all
exchange of today and with neighbour-only messages.

    PYTHONPATH=python /usr/bin/python3 -m houle_tools.bench.mpi_model results/mpi-scaling/scaling.json [--out model.md]
"""
import argparse
import json
import math
import sys

# --- inputs that are not measured by houle_tools.bench.mpi_scaling (each with its source) -------------
EPS_OVER_DX = 1.33          # houle's default eps (docs/scheme.md)
HALO_LAYERS = 3 * EPS_OVER_DX  # halo width 3 eps in lattice layers (src/parallel/decompose.hpp)
T3D_US = 20.1               # CPU us per particle-step, 3D, 1 thread (docs/performance.md, Scaling)
BYTES_3D = 72               # sizeof(ParticleRecord<3>): pos, vel 2 x 24, rho, mass 16, id 4, padding
STEPS_EXCHANGES = 4         # per step: 3 halo exchanges (SSP-RK3 stages) + 1 migration
COLLECTIVES_PER_EXCHANGE = 2  # MPI_Alltoall of the counts + MPI_Alltoallv of the data
# Cost of a halo particle relative to an owned one. Pairs: each pair is evaluated once, so an
# owned particle costs n/2 pair evaluations (n neighbours); a pair across a subdomain face is
# evaluated on both sides, once more than serially: a halo particle at depth d into the band of
# width w has the fraction (w - d)^2 (2w + d) / (4 w^3) of its support sphere inside the owned
# region, 3/16 on average over the band, i.e. 3n/16 extra pairs = 0.375 x an owned particle.
# Besides, it is packed, sent, unpacked, mirrored at walls and sorted into the view (view and
# ghosts are ~6 % of an RHS, docs/performance.md "Where the time goes"): 0.05, an assumption.
GAMMA = 2 * 3 / 16 + 0.05
IMBALANCE = 1.05            # largest / mean work per process, a wave flume (assumption)
# Interconnect (assumptions): HDR InfiniBand, 200 Gb/s = 25 GB/s per port; MPI latency 1.2 us
# (Azure HBv3 HDR InfiniBand, docs.azure.cn/en-us/virtual-machines/hbv3-performance). Per process
# we take 1.5 us and 10 GB/s: a node's port is shared by the processes that talk off-node.
CLUSTER_LATENCY_S = 1.5e-6
CLUSTER_BANDWIDTH = 10e9
# The 3D flume: 30 m x 1 m, 0.5 m of water, 10^8 particles -> dx = (15 m^3 / 10^8)^(1/3).
FLUME = dict(length=30.0, width=1.0, depth=0.5, particles=1e8)


def flume_lattice(f):
    dx = (f["length"] * f["width"] * f["depth"] / f["particles"]) ** (1 / 3)
    return dx, f["length"] / dx, f["width"] / dx, f["depth"] / dx


def halo_particles(sx, sy, nz, cut_x, cut_y, layers=HALO_LAYERS):
    """Particles within `layers` of an interior subdomain sx x sy x nz (in lattice spacings),
    cut along x and/or y: the halo one process receives per exchange."""
    ex = 2 * layers if cut_x else 0.0
    ey = 2 * layers if cut_y else 0.0
    return ((sx + ex) * (sy + ey) - sx * sy) * nz


def best_grid(P, nx, ny):
    """px x py = P minimising the halo of a subdomain (py divides P, py <= ny / 2)."""
    best = None
    for py in range(1, P + 1):
        if P % py or ny / py < 2:
            continue
        px = P // py
        h = halo_particles(nx / px, ny / py, 1.0, px > 1, py > 1)
        if best is None or h < best[2]:
            best = (px, py, h)
    return best[0], best[1]


def predict(P, T, px, py, nx, ny, nz, alpha, beta, neighbour_only):
    own = nx * ny * nz / P
    sx, sy = nx / px, ny / py
    h = halo_particles(sx, sy, nz, px > 1, py > 1)
    t_c = T3D_US * 1e-6
    compute = t_c * (own + GAMMA * h) / T * IMBALANCE
    # Messages per collective: today's all-to-all exchanges with all P - 1 others (pairwise
    # algorithm, also for empty messages); neighbour-only with those within the halo width.
    reach_x = math.ceil(HALO_LAYERS / sx) if px > 1 else 0
    reach_y = math.ceil(HALO_LAYERS / sy) if py > 1 else 0
    neighbours = (2 * reach_x + 1) * (2 * reach_y + 1) - 1
    messages = neighbours if neighbour_only else P - 1
    exchange = COLLECTIVES_PER_EXCHANGE * messages * alpha + h * BYTES_3D / beta
    comm = STEPS_EXCHANGES * exchange + 2 * alpha * math.log2(P)  # + the dt allreduce
    ideal = t_c * nx * ny * nz / (P * T)
    return dict(P=P, T=T, px=px, py=py, own=own, halo=h, halo_ratio=h / own,
                thickness=sx, width=sy, compute=compute, comm=comm, step=compute + comm,
                efficiency=ideal / (compute + comm), neighbours=neighbours)


def check_2d(m):
    """The model's halo and exchange time for the measured 2-process dam break."""
    r = next(x for x in m["strong"] if x["processes"] == 2 and x["threads"] == 1)
    per_exchange = r["halo_particles_per_step"] * r["steps"] / r["halo_exchanges"]
    face = 2.0 / 0.004  # the slab boundary cuts the 2 m column: 500 particles high
    predicted = 2 * HALO_LAYERS * face  # both processes send one face each
    p = m["pingpong"]
    bytes_per_exchange = per_exchange * r["bytes_per_halo_particle"] / 2  # per process
    t_ex = COLLECTIVES_PER_EXCHANGE * p["latency_s"] + bytes_per_exchange / p["bandwidth_Bps"]
    return dict(measured=per_exchange, predicted=predicted,
                bytes=r["bytes_per_halo_particle"],
                exchange_measured=r["exchange_s_per_step_max"],
                exchange_model=(STEPS_EXCHANGES * t_ex),
                compute_per_step=r["loop_cpu_s"] / r["steps"] / 2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scaling_json")
    ap.add_argument("--out", help="also write the tables to this file")
    args = ap.parse_args()
    m = json.load(open(args.scaling_json))
    lines = []
    base = next(r for r in m["strong"] if r["processes"] == 1 and r["threads"] == 1)
    p = m["pingpong"]
    c = check_2d(m)
    lines += [
        "Measured on this machine (houle_tools.bench.mpi_scaling):", "",
        f"* compute: {base['loop_cpu_us_per_particle_step']:.2f} CPU us per particle-step in 2D "
        f"(strong case, 1 x 1); 3D: {T3D_US} us (docs/performance.md, Scaling);",
        f"* halo of the 2-process dam break: {c['measured']:.0f} particles per exchange, the face "
        f"model (2 x {HALO_LAYERS:.2f} layers x 500 particles) {c['predicted']:.0f}; "
        f"{c['bytes']:.0f} bytes per halo particle (3D: {BYTES_3D});",
        f"* ping-pong: latency {1e6 * p['latency_s']:.2f} us, bandwidth "
        f"{p['bandwidth_Bps'] / 1e9:.2f} GB/s (shared memory, one machine);",
        f"* time in the exchanges per step, 2 processes: {1e3 * c['exchange_measured']:.2f} ms "
        f"measured (transfer + waiting for the other process) against "
        f"{1e3 * c['exchange_model']:.3f} ms of latency and transfer in the model; compute "
        f"{1e3 * c['compute_per_step']:.0f} CPU ms per step and process.", ""]
    dx, nx, ny, nz = flume_lattice(FLUME)
    lines += [f"3D flume {FLUME['length']:g} m x {FLUME['width']:g} m, {FLUME['depth']:g} m of "
              f"water, 10^8 particles: dx = {1e3 * dx:.2f} mm, {nx:.0f} x {ny:.0f} x {nz:.0f} "
              f"lattice; halo {HALO_LAYERS:.2f} layers; cluster: latency "
              f"{1e6 * CLUSTER_LATENCY_S:.1f} us, {CLUSTER_BANDWIDTH / 1e9:.0f} GB/s per process; "
              f"imbalance {IMBALANCE}, halo particle cost {GAMMA:.3f} x an owned one.", "",
              "| processes x threads | decomposition | subdomain (lattice spacings) | own particles | "
              "halo / own | compute / step | exchange / step, all-to-all | efficiency, all-to-all | "
              "exchange / step, neighbours only | efficiency, neighbours only |",
              "|---|---|---|---|---|---|---|---|---|---|"]
    for P in (64, 1024):
        for T in (1, 16):
            for kind in ("slabs", "grid"):
                px, py = (P, 1) if kind == "slabs" else best_grid(P, nx, ny)
                a = predict(P, T, px, py, nx, ny, nz, CLUSTER_LATENCY_S, CLUSTER_BANDWIDTH, False)
                b = predict(P, T, px, py, nx, ny, nz, CLUSTER_LATENCY_S, CLUSTER_BANDWIDTH, True)
                lines.append(
                    f"| {P} x {T} | {kind} {px} x {py} | {a['thickness']:.1f} x {a['width']:.1f} x "
                    f"{nz:.0f} | {a['own']:.3g} | {a['halo_ratio']:.2f} | {1e3 * a['compute']:.0f} ms | "
                    f"{1e3 * a['comm']:.1f} ms | {a['efficiency']:.2f} | {1e3 * b['comm']:.2f} ms | "
                    f"{b['efficiency']:.2f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if args.out:
        open(args.out, "w").write(text)


if __name__ == "__main__":
    sys.exit(main())
