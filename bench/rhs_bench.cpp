// Benchmarks of one right-hand-side evaluation (Solver::compute_rates) and of its two parts:
//   * ghost generation + neighbour view build (Solver::build_view),
//   * the pair loop alone (evaluate_fluid_rates on a prebuilt view).
// Two blocks of still water in a tank, hydrostatic density as the case setup builds it:
//   2D: 400 x 250 particles at dx = 0.004 m (100 000), bottom + two side walls;
//   3D: 80 x 50 x 50 particles at dx = 0.01 m (200 000), bottom + four side walls.
// eps = 1.33 dx, c0 = 10 sqrt(g H). Each benchmark takes the OpenMP thread count as its argument
// (omp_set_num_threads) and is timed in wall-clock time (UseRealTime). docs/performance.md has the
// figures and how they were obtained.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <vector>

#include "sim/solver.hpp"

namespace {

using namespace houle;

constexpr double kG = 9.81;
constexpr double kRho0 = 1000.0;
constexpr double kEpsOverDx = 1.33;

template <int D> struct BlockSpec;
template <> struct BlockSpec<2> {
  static constexpr int n[2] = {400, 250};
  static constexpr double dx = 0.004;
};
template <> struct BlockSpec<3> {
  static constexpr int n[3] = {80, 50, 50};
  static constexpr double dx = 0.01;
};

template <int D> Wall<D> fixed_wall(const char* name, const Vec<D>& point, const Vec<D>& normal) {
  Wall<D> w;
  w.name = name;
  w.point0 = point;
  w.normal = normal;
  w.direction = normal;
  return w;
}

/// A block of water at rest filling a tank [0, L] (x, y) from the bottom z = 0 to z = H: lattice
/// points at dx/2 from the faces, rho = rho0 (1 + P/B)^(1/7) with P = rho0 g (H - z),
/// mass = rho dx^D. Walls: the bottom and every side (no lid).
template <int D>
std::unique_ptr<Solver<D>> make_block(const std::array<int, D>& counts, double dx) {
  Vec<D> size;
  for (int k = 0; k < D; ++k)
    size[k] = counts[static_cast<std::size_t>(k)] * dx;
  const double depth = size[D - 1];
  const double c0 = 10.0 * std::sqrt(kG * depth);
  const TaitEos eos(kRho0, c0);
  const double cell_volume = std::pow(dx, D);

  ParticleSet<D> p;
  const int nz = counts[D - 1];
  const int ny = D == 3 ? counts[1] : 1;
  for (int kz = 0; kz < nz; ++kz)
    for (int ky = 0; ky < ny; ++ky)
      for (int kx = 0; kx < counts[0]; ++kx) {
        Vec<D> x;
        x[0] = (kx + 0.5) * dx;
        if constexpr (D == 3) x[1] = (ky + 0.5) * dx;
        x[D - 1] = (kz + 0.5) * dx;
        const double rho = eos.density(kRho0 * kG * (depth - x[D - 1]));
        p.push_back(x, Vec<D>::zero(), rho, rho * cell_volume);
      }

  std::vector<Wall<D>> walls;
  walls.push_back(fixed_wall<D>("bottom", Vec<D>::zero(), Vec<D>::unit(D - 1)));
  for (int k = 0; k < D - 1; ++k) {
    walls.push_back(fixed_wall<D>("side_min", Vec<D>::zero(), Vec<D>::unit(k)));
    Vec<D> far = Vec<D>::zero();
    far[k] = size[k];
    walls.push_back(fixed_wall<D>("side_max", far, -Vec<D>::unit(k)));
  }

  Vec<D> gravity = Vec<D>::zero();
  gravity[D - 1] = -kG;
  SolverOptions opt;
  opt.dx = dx;
  opt.eps = kEpsOverDx * dx;
  opt.rho0 = kRho0;
  opt.c0 = c0;
  Vec<D> lo, hi;
  for (int k = 0; k < D; ++k) {
    lo[k] = -size[k];
    hi[k] = 2.0 * size[k];
  }
  return std::make_unique<Solver<D>>(std::move(p), std::move(walls), gravity, opt, lo, hi);
}

/// One solver per dimension, built on first use and shared by the benchmarks (compute_rates and
/// build_view leave the particles unchanged, so every evaluation does the same work).
template <int D> Solver<D>& block() {
  static std::unique_ptr<Solver<D>> s = [] {
    std::array<int, D> n;
    for (int k = 0; k < D; ++k)
      n[static_cast<std::size_t>(k)] = BlockSpec<D>::n[k];
    return make_block<D>(n, BlockSpec<D>::dx);
  }();
  return *s;
}

template <class V> constexpr double elem(const V&) {
  return sizeof(typename V::value_type);
}

/// Bytes of particle storage per fluid particle, counted as sizeof(element) x length for:
///   ParticleSet fields (pos, vel, rho, mass, id) and the solver's per-particle buffers (dudt,
///   drhodt, and the RK start state pos0, vel0, rho0, allocated by the first step()): per fluid
///   particle;
///   GhostSet fields (pos, vel, rho, mass, source, walls): per ghost;
///   NeighborView arrays (x, u, rho, vol, source, and the pair loop's per-entry sums
///   pair_sums; the cell grid keeps no per-point array once the view is built): per view entry
///   (fluid + ghost);
///   the cell grid's per-cell arrays (the starts, and one row of counts per thread): per cell.
/// Vector capacity slack and the small fixed-size members are not counted.
template <int D> double bytes_per_particle(const Solver<D>& s) {
  const ParticleSet<D>& p = s.particles();
  const NeighborView<D>& v = s.view();
  const double nf = static_cast<double>(p.size());
  const double nv = static_cast<double>(v.size());
  const double ng = nv - nf;
  const double per_fluid = 2 * elem(p.pos) + elem(p.rho) + elem(p.mass) + elem(p.id) +
                           3 * elem(s.acceleration()) + 2 * elem(s.density_rate());
  const double per_ghost =
      2 * sizeof(Vec<D>) + 2 * sizeof(double) + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  const double per_entry =
      2.0 * D * sizeof(double) + elem(v.rho) + elem(v.vol) + elem(v.source) +
      static_cast<double>(v.grid.order().size()) / static_cast<double>(v.size()) *
          sizeof(std::uint32_t) +
      static_cast<double>(v.pair_sums.size()) / static_cast<double>(v.size()) * sizeof(double);
  const double cell_bytes = static_cast<double>(v.grid.cell_bytes());
  return (nf * per_fluid + ng * per_ghost + nv * per_entry + cell_bytes) / nf;
}

template <int D> void set_common_counters(benchmark::State& state, const Solver<D>& s) {
  const double nf = static_cast<double>(s.particles().size());
  state.counters["particles"] = nf;
  state.counters["ghosts"] = static_cast<double>(s.view().size()) - nf;
  state.counters["bytes_per_particle"] = bytes_per_particle(s);
}

/// Full right-hand side: ghosts + view + pair loop.
template <int D> void rhs(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Solver<D>& s = block<D>();
  s.compute_rates(0.0); // warm-up, and the counters below need a built view
  const std::uint64_t pairs0 = s.pair_interactions();
  for (auto _ : state) {
    s.compute_rates(0.0);
    benchmark::DoNotOptimize(s.acceleration().data());
    benchmark::ClobberMemory();
  }
  const double pairs = static_cast<double>(s.pair_interactions() - pairs0);
  const double nf = static_cast<double>(s.particles().size());
  const double iters = static_cast<double>(state.iterations());
  set_common_counters(state, s);
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["particle_updates_per_s"] =
      benchmark::Counter(nf * iters, benchmark::Counter::kIsRate);
  state.counters["neighbours_per_particle"] = pairs / (iters * nf);
}

/// Ghost generation + neighbour view (cell sort and copy) alone.
template <int D> void build_view(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Solver<D>& s = block<D>();
  s.build_view(0.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.build_view(0.0).x[0].data());
    benchmark::ClobberMemory();
  }
  const double nf = static_cast<double>(s.particles().size());
  set_common_counters(state, s);
  state.counters["particle_updates_per_s"] =
      benchmark::Counter(nf * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// The pair loop alone, on a view built once, with the interaction compute_rates uses.
template <int D> void pair_loop(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Solver<D>& s = block<D>();
  NeighborView<D> view = s.build_view(0.0); // a copy: the pass keeps its sums in the view
  const FluidRatesOptions& fo = s.fluid_rates_options();
  const std::size_t nf = s.particles().size();
  std::vector<Vec<D>> dudt(nf);
  std::vector<double> drhodt(nf);
  double pairs = 0.0;
  for (auto _ : state) {
    pairs +=
        static_cast<double>(evaluate_fluid_rates(view, s.kernel(), s.gravity(), fo, dudt, drhodt));
    benchmark::DoNotOptimize(dudt.data());
    benchmark::ClobberMemory();
  }
  const double iters = static_cast<double>(state.iterations());
  set_common_counters(state, s);
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["particle_updates_per_s"] =
      benchmark::Counter(static_cast<double>(nf) * iters, benchmark::Counter::kIsRate);
  state.counters["neighbours_per_particle"] = pairs / (iters * static_cast<double>(nf));
}

/// Cost per particle-step against size: whole SSP-RK3 steps (3 RHS, the update, the reorder every
/// 10 steps) of a block of about state.range(0) particles at rest, aspect 8:5 (2D) or 8:5:5 (3D)
/// at the spacing of the fixed-size blocks. The first step (allocation of the RK buffers) is not
/// timed. Counter: seconds_per_particle_step (CPU time of all threads is in perf stat, not here).
template <int D> void step_scaling(benchmark::State& state) {
  const double target = static_cast<double>(state.range(0));
  std::array<int, D> n;
  // n_x : n_y (: n_z) = 8 : 5 (: 5), product = target.
  const double unit = std::pow(target / (D == 2 ? 40.0 : 200.0), 1.0 / D);
  n[0] = static_cast<int>(std::lround(8 * unit));
  for (int k = 1; k < D; ++k)
    n[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(5 * unit));
  auto s = make_block<D>(n, BlockSpec<D>::dx);
  s->step(1.0);
  std::uint64_t steps = 0;
  for (auto _ : state) {
    s->step(1.0);
    ++steps;
  }
  const double nf = static_cast<double>(s->particles().size());
  set_common_counters(state, *s);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(nf * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["neighbours_per_particle"] = static_cast<double>(s->pair_interactions()) /
                                              (static_cast<double>(s->rhs_evaluations()) * nf);
}

void BM_Rhs2D(benchmark::State& s) {
  rhs<2>(s);
}
void BM_Rhs3D(benchmark::State& s) {
  rhs<3>(s);
}
void BM_BuildView2D(benchmark::State& s) {
  build_view<2>(s);
}
void BM_BuildView3D(benchmark::State& s) {
  build_view<3>(s);
}
void BM_PairLoop2D(benchmark::State& s) {
  pair_loop<2>(s);
}
void BM_PairLoop3D(benchmark::State& s) {
  pair_loop<3>(s);
}

#define HOULE_RHS_BENCH(fn)                                                                        \
  BENCHMARK(fn)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond)

void BM_StepScaling2D(benchmark::State& s) {
  step_scaling<2>(s);
}
void BM_StepScaling3D(benchmark::State& s) {
  step_scaling<3>(s);
}
// Registered only when HOULE_BENCH_SCALING is set (minutes of CPU, up to ~2.5 GB of memory); the
// thread count is OMP_NUM_THREADS.
const bool kScalingRegistered = [] {
  if (!std::getenv("HOULE_BENCH_SCALING")) return false;
  auto* b2 = benchmark::RegisterBenchmark("BM_StepScaling2D", BM_StepScaling2D);
  for (int n : {10'000, 100'000, 1'000'000, 10'000'000})
    b2->Arg(n);
  auto* b3 = benchmark::RegisterBenchmark("BM_StepScaling3D", BM_StepScaling3D);
  for (int n : {10'000, 100'000, 1'000'000})
    b3->Arg(n);
  for (auto* b : {b2, b3})
    b->ArgName("particles")->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
  return true;
}();

HOULE_RHS_BENCH(BM_Rhs2D);
HOULE_RHS_BENCH(BM_BuildView2D);
HOULE_RHS_BENCH(BM_PairLoop2D);
HOULE_RHS_BENCH(BM_Rhs3D);
HOULE_RHS_BENCH(BM_BuildView3D);
HOULE_RHS_BENCH(BM_PairLoop3D);

} // namespace

BENCHMARK_MAIN();
