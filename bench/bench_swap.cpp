// Google Benchmark: the whole swap of a mesh (Delaunay then max-min sine, boundary mutable),
// native, per mesh: with the attack on the bad tets (the default) and without it (the paper's
// swaps, --no-attack), side by side. MESHSWAP_SHARED_DATA names the folder of rand1.vtk / rand2.vtk (default
// ../shared/data beside the working directory); a missing mesh skips its benchmark.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "db/convert.hpp"
#include "io/mesh_io.hpp"
#include "swap_run.hpp"

namespace {

using namespace meshswap;

std::filesystem::path shared_mesh(const char* name) {
  const char* dir = std::getenv("MESHSWAP_SHARED_DATA");
  return std::filesystem::path(dir ? dir : "../shared/data") / name;
}

void swap_native(benchmark::State& state, const char* name, bool attack = true) {
  const auto file = shared_mesh(name);
  if (!std::filesystem::exists(file)) {
    state.SkipWithError((file.string() + " not found").c_str());
    return;
  }
  const io::MeshData data = io::read_mesh(file);
  cli::SwapPlan plan;
  plan.criteria = {swap::Criterion::delaunay, swap::Criterion::max_min_sine};
  plan.boundary_mutable = true;
  plan.attack_worst = attack;
  std::size_t swaps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    db::MeshDb mesh = db::from_mesh_data(data);
    state.ResumeTiming();
    swaps = cli::run_swaps(mesh, plan).swaps();
  }
  state.counters["swaps"] = static_cast<double>(swaps);
  state.counters["swaps/s"] = benchmark::Counter(static_cast<double>(swaps), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SwapRand1Native(benchmark::State& state) { swap_native(state, "rand1.vtk"); }
void BM_SwapRand1NativeNoAttack(benchmark::State& state) { swap_native(state, "rand1.vtk", false); }
void BM_SwapRand2Native(benchmark::State& state) { swap_native(state, "rand2.vtk"); }
void BM_SwapRand2NativeNoAttack(benchmark::State& state) { swap_native(state, "rand2.vtk", false); }
BENCHMARK(BM_SwapRand1Native)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwapRand1NativeNoAttack)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwapRand2Native)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SwapRand2NativeNoAttack)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
