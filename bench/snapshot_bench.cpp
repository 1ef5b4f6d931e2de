// Writing a particle snapshot (docs/running.md, "Compressed snapshots"): a real snapshot of a run,
// named by the environment variable HOULE_SNAPSHOT (a .vtu houle wrote), re-encoded with the
// fields, types and time it holds and written to disk as the runner writes it (atomically, with
// its fsync), raw (arg 0) and zlib-compressed (arg 1); the counter `bytes` is the file's size.
// The read side (arg as well) is what `houle render` and a restart of the series pay.
//
//   houle run cases/dam_break_2d.toml --out /tmp/db2
//   HOULE_SNAPSHOT=/tmp/db2/particles_000010.vtu build/houle_bench --benchmark_filter=Snapshot
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/vtu_reader.hpp"
#include "io/vtu_writer.hpp"

namespace {

using namespace houle;

/// The snapshot's arrays in the types the runner writes them in (the reader gives doubles).
struct Loaded {
  VtuSnapshot s;
  std::vector<std::vector<std::uint32_t>> u32;
  std::vector<std::vector<std::int32_t>> i32;
  std::vector<std::vector<float>> f32;
  std::vector<VtuField> fields;
};

const Loaded* loaded() {
  static const Loaded* l = []() -> const Loaded* {
    const char* path = std::getenv("HOULE_SNAPSHOT");
    if (path == nullptr) return nullptr;
    auto* out = new Loaded;
    out->s = read_vtu(path);
    for (const VtuArray& a : out->s.arrays) {
      const int c = a.components;
      const auto field = [&](VtuField::Data d) {
        return c == 1 ? VtuField::scalar(a.name, d) : VtuField::vector(a.name, d, c);
      };
      if (a.type == "UInt32") {
        out->u32.emplace_back(a.values.begin(), a.values.end());
        out->fields.push_back(field(out->u32.back().data()));
      } else if (a.type == "Int32") {
        out->i32.emplace_back(a.values.begin(), a.values.end());
        out->fields.push_back(field(out->i32.back().data()));
      } else if (a.type == "Float32") {
        out->f32.emplace_back(a.values.begin(), a.values.end());
        out->fields.push_back(field(out->f32.back().data()));
      } else {
        out->fields.push_back(field(a.values.data()));
      }
    }
    return out;
  }();
  return l;
}

VtuCompression compression_of(const benchmark::State& state) {
  return state.range(0) == 1 ? VtuCompression::zlib : VtuCompression::none;
}

void BM_WriteSnapshot(benchmark::State& state) {
  const Loaded* l = loaded();
  if (l == nullptr) {
    state.SkipWithError("set HOULE_SNAPSHOT to a .vtu houle wrote");
    return;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::filesystem::path file = dir / "houle_snapshot_bench.vtu";
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text =
        format_vtu(l->s.n, 3, l->s.points.data(), l->fields, l->s.time, compression_of(state));
    write_file_atomic(file, text);
    bytes = text.size();
  }
  std::filesystem::remove(file);
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["particles"] = static_cast<double>(l->s.n);
}

void BM_ReadSnapshot(benchmark::State& state) {
  const Loaded* l = loaded();
  if (l == nullptr) {
    state.SkipWithError("set HOULE_SNAPSHOT to a .vtu houle wrote");
    return;
  }
  const std::string text =
      format_vtu(l->s.n, 3, l->s.points.data(), l->fields, l->s.time, compression_of(state));
  for (auto _ : state) {
    const VtuSnapshot r = parse_vtu(text, "bench.vtu");
    benchmark::DoNotOptimize(r.points.data());
  }
  state.counters["bytes"] = static_cast<double>(text.size());
}

BENCHMARK(BM_WriteSnapshot)
    ->ArgName("zlib")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadSnapshot)
    ->ArgName("zlib")
    ->Arg(0)
    ->Arg(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

} // namespace
