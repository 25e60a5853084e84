// Google Benchmark: our hand-written containers and algorithms beside the libraries already
// linked that could replace them (Boost, which CGAL brings; KJ, which Cap'n Proto brings; the
// standard library), on the same inputs, in the sizes the swap uses them at:
//   boost::heap::d_ary_heap (arity 4; the worst-first queue's, in place of our FourAryHeap
//                          since it was faster here and in the swap)   std::priority_queue
//   FlatMap                kj::HashMap, std::unordered_map; and as an index read in a swap's order
//   sort_by_key (radix)    std::sort, boost::sort::spreadsort
//   UnionFind              boost::disjoint_sets_with_storage
//   FixedVector            boost::container::static_vector
// Run: build/release/client/bench_support (ratios side by side, one run).
#include <benchmark/benchmark.h>

#include <boost/container/static_vector.hpp>
#include <boost/heap/d_ary_heap.hpp>
#include <boost/pending/disjoint_sets.hpp>
#include <boost/sort/spreadsort/spreadsort.hpp>
#include <kj/debug.h>
#include <kj/map.h>

#include <algorithm>
#include <cstdint>
#include <queue>
#include <random>
#include <unordered_map>
#include <utility>
#include <vector>

#include "io/union_find.hpp"
#include "support/fixed_vector.hpp"
#include "support/flat_map.hpp"
#include "support/radix_sort.hpp"

namespace {

using Item = std::pair<double, std::uint64_t>;  // the worst-first queue's (quality, face)

std::vector<Item> random_items(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> quality(0, 1);
  std::vector<Item> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {quality(rng), i};
  return out;
}

// ---- heaps: push all, pop all (a min-heap by quality)

template <class Heap>
void heap_push_pop(benchmark::State& state) {
  const auto items = random_items(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    Heap heap;
    for (const auto& i : items) heap.push(i);
    double sum = 0;
    while (!heap.empty()) sum += heap.top().first, heap.pop();
    benchmark::DoNotOptimize(sum);
  }
}

using BoostDAryHeap = boost::heap::d_ary_heap<Item, boost::heap::arity<4>, boost::heap::compare<std::greater<Item>>>;
using StdPriorityQueue = std::priority_queue<Item, std::vector<Item>, std::greater<Item>>;

// ---- hash maps of handles: insert n, look each up, erase half

std::vector<std::uint64_t> random_handles(std::size_t n) {
  std::mt19937_64 rng(11);
  std::vector<std::uint64_t> out(n);
  for (auto& h : out) h = rng() >> 16;
  return out;
}

void map_ours(benchmark::State& state) {
  const auto keys = random_handles(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    meshswap::swap::FlatMap<std::uint64_t, std::uint32_t> map;
    for (std::uint32_t i = 0; i < keys.size(); ++i) map[keys[i]] = i;
    std::uint64_t sum = 0;
    for (const auto k : keys) sum += *map.find(k);
    for (std::size_t i = 0; i < keys.size(); i += 2) map.erase(keys[i]);
    benchmark::DoNotOptimize(sum);
  }
}

void map_kj_hash_map(benchmark::State& state) {
  const auto keys = random_handles(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    kj::HashMap<std::uint64_t, std::uint32_t> map;
    for (std::uint32_t i = 0; i < keys.size(); ++i) map.upsert(keys[i], i, [](std::uint32_t& old, std::uint32_t v) { old = v; });
    std::uint64_t sum = 0;
    for (const auto k : keys) sum += KJ_ASSERT_NONNULL(map.find(k));
    for (std::size_t i = 0; i < keys.size(); i += 2) map.erase(keys[i]);
    benchmark::DoNotOptimize(sum);
  }
}

void map_std_unordered_map(benchmark::State& state) {
  const auto keys = random_handles(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    std::unordered_map<std::uint64_t, std::uint32_t> map;
    for (std::uint32_t i = 0; i < keys.size(); ++i) map[keys[i]] = i;
    std::uint64_t sum = 0;
    for (const auto k : keys) sum += map.find(k)->second;
    for (std::size_t i = 0; i < keys.size(); i += 2) map.erase(keys[i]);
    benchmark::DoNotOptimize(sum);
  }
}

// ---- hash maps as the views use them: an index of a mesh's handles, filled once at its size
// (HandleIndex, reserve then insert), then read in the order a swap meets the handles, which
// is not the order they were listed in (shuffled here)

std::vector<std::uint64_t> shuffled(std::vector<std::uint64_t> keys) {
  std::shuffle(keys.begin(), keys.end(), std::mt19937_64(17));
  return keys;
}

void index_ours(benchmark::State& state) {
  const auto keys = random_handles(static_cast<std::size_t>(state.range(0)));
  const auto met = shuffled(keys);
  for (auto _ : state) {
    meshswap::swap::FlatMap<std::uint64_t, std::uint32_t> map;
    map.reserve(keys.size());
    for (std::uint32_t i = 0; i < keys.size(); ++i) map.try_emplace(keys[i], i);
    std::uint64_t sum = 0;
    for (const auto k : met) sum += *map.find(k);
    benchmark::DoNotOptimize(sum);
  }
}

void index_kj_hash_map(benchmark::State& state) {
  const auto keys = random_handles(static_cast<std::size_t>(state.range(0)));
  const auto met = shuffled(keys);
  for (auto _ : state) {
    kj::HashMap<std::uint64_t, std::uint32_t> map;
    map.reserve(keys.size());
    for (std::uint32_t i = 0; i < keys.size(); ++i) map.insert(keys[i], i);
    std::uint64_t sum = 0;
    for (const auto k : met) sum += KJ_ASSERT_NONNULL(map.find(k));
    benchmark::DoNotOptimize(sum);
  }
}

// ---- sorting (quality, face) pairs by quality

void sort_ours_radix(benchmark::State& state) {
  const auto items = random_items(static_cast<std::size_t>(state.range(0)));
  std::vector<Item> work, scratch;
  for (auto _ : state) {
    work = items;
    meshswap::swap::sort_by_key(std::span<Item>(work), scratch);
    benchmark::DoNotOptimize(work.data());
  }
}

void sort_std_sort(benchmark::State& state) {
  const auto items = random_items(static_cast<std::size_t>(state.range(0)));
  std::vector<Item> work;
  for (auto _ : state) {
    work = items;
    std::sort(work.begin(), work.end(), [](const Item& a, const Item& b) { return a.first < b.first; });
    benchmark::DoNotOptimize(work.data());
  }
}

void sort_boost_spreadsort(benchmark::State& state) {
  const auto items = random_items(static_cast<std::size_t>(state.range(0)));
  std::vector<Item> work;
  struct Shift {
    std::int64_t operator()(const Item& x, unsigned offset) const {
      return static_cast<std::int64_t>(meshswap::swap::ordered_bits(x.first) >> 1 >> offset);
    }
  };
  for (auto _ : state) {
    work = items;
    boost::sort::spreadsort::integer_sort(work.begin(), work.end(), Shift(),
                                          [](const Item& a, const Item& b) { return a.first < b.first; });
    benchmark::DoNotOptimize(work.data());
  }
}

// ---- union-find: n elements, n random unions, then every element's root

std::vector<std::pair<std::size_t, std::size_t>> random_pairs(std::size_t n) {
  std::mt19937_64 rng(13);
  std::uniform_int_distribution<std::size_t> any(0, n - 1);
  std::vector<std::pair<std::size_t, std::size_t>> out(n);
  for (auto& p : out) p = {any(rng), any(rng)};
  return out;
}

void union_find_ours(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto pairs = random_pairs(n);
  for (auto _ : state) {
    meshswap::io::detail::UnionFind sets(n);
    for (const auto& [a, b] : pairs) sets.unite(a, b);
    std::size_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += sets.find(i);
    benchmark::DoNotOptimize(sum);
  }
}

void union_find_boost_disjoint_sets(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto pairs = random_pairs(n);
  for (auto _ : state) {
    boost::disjoint_sets_with_storage<> sets(n);
    for (std::size_t i = 0; i < n; ++i) sets.make_set(i);
    for (const auto& [a, b] : pairs) sets.union_set(a, b);
    std::size_t sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += sets.find_set(i);
    benchmark::DoNotOptimize(sum);
  }
}

// ---- small vectors on the stack: an edge ring's worth (up to 16), filled and read

template <class SmallVector>
void small_vector_fill_read(benchmark::State& state) {
  for (auto _ : state) {
    std::uint64_t sum = 0;
    for (int round = 0; round < 1000; ++round) {
      SmallVector v;
      for (std::uint32_t i = 0; i < 16; ++i) v.push_back(i + static_cast<std::uint32_t>(round));
      for (std::size_t i = 0; i < v.size(); ++i) sum += v[i];
    }
    benchmark::DoNotOptimize(sum);
  }
}

using OurFixedVector = meshswap::swap::FixedVector<std::uint32_t, 16>;
using BoostStaticVector = boost::container::static_vector<std::uint32_t, 16>;

}  // namespace

// Sizes: the worst-first queue and the handle maps hold about a mesh's faces (10^4 to 10^6);
// the classification's union-find a boundary's facets.
BENCHMARK_TEMPLATE(heap_push_pop, BoostDAryHeap)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK_TEMPLATE(heap_push_pop, StdPriorityQueue)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(map_ours)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(map_kj_hash_map)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(map_std_unordered_map)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(index_ours)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(index_kj_hash_map)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(sort_ours_radix)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(sort_std_sort)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(sort_boost_spreadsort)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(union_find_ours)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK(union_find_boost_disjoint_sets)->Arg(1 << 14)->Arg(1 << 20);
BENCHMARK_TEMPLATE(small_vector_fill_read, OurFixedVector);
BENCHMARK_TEMPLATE(small_vector_fill_read, BoostStaticVector);

BENCHMARK_MAIN();
