#include "parallel/patch_rounds.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <thread>
#include <utility>

#include "parallel/patch_cut.hpp"
#include "parallel/tet_patch.hpp"

namespace meshswap::swap {

namespace {

void add_result(Swap3DResult& total, const Swap3DResult& part) {
  total.swaps += part.swaps;
  total.flips += part.flips;
  total.pass_limit_hit = total.pass_limit_hit || part.pass_limit_hit;
  total.deadline_hit = total.deadline_hit || part.deadline_hit;
  for (const auto& [kind, n] : part.by_kind) total.by_kind[kind] += n;
}

void copy_cell(const TetSoup& from, std::size_t c, TetSoup& to) {
  to.push_back(from.cells[c], from.regions[c], from.face_models[c], from.ids[c]);
}

// A thread's own patch and vertex map, reused from patch to patch.
struct PatchWorkspace {
  explicit PatchWorkspace(std::size_t vertices) : map(vertices, TetPatch::kNone) {}
  TetPatch patch;
  TetPatch::VertexMap map;
};

}  // namespace

// What one patch gives back: its cells (the ones it made named in the patch), its swaps, the
// vertices to try again.
struct PatchRounds::Outcome {
  TetSoup cells;
  SwapLog log;
  std::vector<std::uint32_t> unsettled;
  Swap3DResult result;
};

// One round: the cut's patches swapped on every thread, taken in the blocks' order by the
// calling thread, which puts the next soup together and hands the swaps on.
class PatchRounds::Round {
 public:
  Round(const TetSoup& soup, const PatchCut& cut, std::span<const std::uint8_t> unsettled,
        const Swap3DSettings& settings)
      : soup_(soup),
        cut_(cut),
        unsettled_(unsettled),
        settings_(settings),
        outcomes_(cut.count()),
        ready_(std::make_unique<std::atomic<bool>[]>(cut.count())) {}

  /// Runs the round; the next soup goes to `next`, in order: the cells left alone, then each
  /// block's. Returns the vertices to try again (empty: none).
  std::vector<std::uint8_t> run(unsigned threads, TetSoup& next, std::uint64_t& next_id, const PatchSwaps& made,
                                Swap3DResult& total) {
    std::vector<std::jthread> helpers;
    {
      StopAtExit stop{failed_};  // also when taking throws: the helpers stop, then join
      const std::size_t wanted = std::min<std::size_t>(std::max(threads, 1u), cut_.count());
      for (std::size_t t = 1; t < wanted; ++t) helpers.emplace_back([this] { help(); });
      take_all(next, next_id, made, total);
    }
    helpers.clear();
    if (failure_) std::rethrow_exception(failure_);
    return any_unsettled_ ? std::move(unsettled_out_) : std::vector<std::uint8_t>{};
  }

 private:
  struct StopAtExit {
    std::atomic<bool>& failed;
    ~StopAtExit() { failed = true; }
  };

  void help() {
    PatchWorkspace work(soup_.coords.size());
    while (swap_next(work)) {
    }
  }

  // Swaps the next patch nobody has taken; false when there is none (or a patch failed).
  bool swap_next(PatchWorkspace& work) {
    if (failed_) return false;
    const std::size_t b = next_.fetch_add(1);
    if (b >= cut_.count()) return false;
    try {
      swap_patch(cut_.of(b), work, outcomes_[b]);
    } catch (...) {
      if (!failed_.exchange(true)) failure_ = std::current_exception();
    }
    ready_[b].store(true, std::memory_order_release);
    ready_[b].notify_one();
    return true;
  }

  void swap_patch(std::span<const std::uint32_t> members, PatchWorkspace& work, Outcome& out) const {
    out.cells.reserve(members.size() + members.size() / 8);
    if (!has_unsettled(members)) {  // nothing in scope: the cells as they are
      for (std::uint32_t c : members) copy_cell(soup_, c, out.cells);
      return;
    }
    work.patch.load(soup_, members, unsettled_, work.map);
    Swapper3D<TetPatch> swapper(work.patch, settings_);
    out.result = swapper.swap_all();
    work.patch.emit_cells(out.cells);
    work.patch.emit_unsettled(out.unsettled);
    out.log = work.patch.take_log();
  }

  bool has_unsettled(std::span<const std::uint32_t> members) const {
    if (unsettled_.empty()) return !members.empty();
    for (std::uint32_t c : members) {
      for (std::uint32_t v : soup_.cells[c]) {
        if (unsettled_[v]) return true;
      }
    }
    return false;
  }

  // The calling thread: takes each patch in order once it is done, and swaps patches itself
  // while the next one to take is not.
  void take_all(TetSoup& next, std::uint64_t& next_id, const PatchSwaps& made, Swap3DResult& total) {
    std::size_t cells = cut_.rest.size();
    for (std::size_t b = 0; b < cut_.count(); ++b) cells += cut_.of(b).size();
    next.clear_cells();
    next.reserve(cells + cells / 8);
    for (std::uint32_t c : cut_.rest) copy_cell(soup_, c, next);
    unsettled_out_.assign(soup_.coords.size(), 0);
    PatchWorkspace work(soup_.coords.size());
    for (std::size_t b = 0; b < cut_.count();) {
      if (failed_) return;
      if (ready_[b].load(std::memory_order_acquire)) {
        take(outcomes_[b], next, next_id, made, total);
        ++b;
      } else if (!swap_next(work)) {
        if (failed_) return;
        ready_[b].wait(false, std::memory_order_acquire);  // every patch is taken: a helper has it
      }
    }
  }

  void take(Outcome& o, TetSoup& next, std::uint64_t& next_id, const PatchSwaps& made, Swap3DResult& total) {
    if (failed_) return;
    const std::uint64_t base = next_id;
    for (std::size_t k = 0; k < o.cells.cell_count(); ++k) {
      next.push_back(o.cells.cells[k], o.cells.regions[k], o.cells.face_models[k], SwapLog::named(o.cells.ids[k], base));
    }
    for (std::uint32_t v : o.unsettled) unsettled_out_[v] = 1;
    any_unsettled_ = any_unsettled_ || !o.unsettled.empty();
    o.log.name_from(base);
    next_id += o.log.new_cells.size();
    if (made && !o.log.swaps.empty()) made(o.log);
    add_result(total, o.result);
    o = {};
  }

  const TetSoup& soup_;
  const PatchCut& cut_;
  std::span<const std::uint8_t> unsettled_;
  const Swap3DSettings& settings_;
  std::vector<Outcome> outcomes_;
  std::unique_ptr<std::atomic<bool>[]> ready_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> failed_{false};
  std::exception_ptr failure_;
  std::vector<std::uint8_t> unsettled_out_;
  bool any_unsettled_ = false;
};

std::vector<std::uint8_t> PatchRounds::swap_round(const TetSoup& soup, const PatchCut& cut,
                                                  std::span<const std::uint8_t> unsettled,
                                                  const Swap3DSettings& settings, unsigned threads, TetSoup& next,
                                                  std::uint64_t& next_id, const PatchSwaps& made, Swap3DResult& total) {
  return Round(soup, cut, unsettled, settings).run(threads, next, next_id, made, total);
}

bool cuts_into_patches(std::size_t cells, const PatchSettings& patches) {
  return patch_blocks_per_axis(cells, patches.cells_per_patch) > 1;
}

PatchRounds::PatchRounds(TetSoup& soup, const PatchSettings& patches)
    : soup_(soup), box_(box_of(soup)), next_id_(soup.cell_count()), patches_(patches) {
  spare_.coords = soup_.coords;
  spare_.model_dims = soup_.model_dims;
}

std::uint32_t PatchRounds::blocks_per_axis() {
  if (!blocks_) {
    const std::uint32_t n = patch_blocks_per_axis(soup_.cell_count(), patches_.cells_per_patch);
    blocks_ = n > 1 && patches_.fit_to_cells ? std::min(n, blocks_cells_fit(soup_, box_)) : n;
  }
  return *blocks_;
}

Swap3DResult PatchRounds::swap_all(const Swap3DSettings& settings, const PatchSwaps& made,
                                   const std::function<void(const Swap3DResult&)>& progress) {
  Swap3DResult total;
  const std::uint32_t n = blocks_per_axis();
  std::vector<std::uint8_t> unsettled;  // empty: every face in scope (the first round)
  std::vector<std::uint8_t> reached;    // the whole rounds' vertices near an unsettled one, so far
  for (std::size_t round = 0;; ++round) {
    const bool whole = n == 1 || round >= patches_.max_cut_rounds;
    const auto in_play = cells_in_play(soup_, unsettled, whole ? &reached : nullptr);
    const PatchCut cut =
        whole ? cut_soup(soup_, box_, 1, 0, in_play) : cut_soup(soup_, box_, n, cut_quarters(round), in_play);
    unsettled = swap_round(soup_, cut, unsettled, settings, patches_.threads, spare_, next_id_, made, total);
    std::swap(soup_, spare_);
    ++total.passes;
    if (progress) progress(total);
    if (unsettled.empty()) break;
    if (settings.deadline && std::chrono::steady_clock::now() >= *settings.deadline) {
      total.deadline_hit = true;  // the soup is whole between rounds
      break;
    }
  }
  blocks_.reset();  // the soup has changed
  return total;
}

}  // namespace meshswap::swap
