#pragma once
// use_huge_page_heap(): malloc's heap kept for reuse and on huge pages, for the programs that
// swap in process (called first thing in main, before any other thread starts).
//
// A page fault can cost far more than the use of the page it maps: on a virtual machine, ~9 us
// per fresh 4 KiB page (470 MB/s), against ~0.2 us per 4 KiB when 2 MiB pages are faulted.
// The arrays made while a swap runs (the block pattern's copy of the mesh, a cavity stream's
// answers, each pass's lists and queue) then cost more in faults than in use, and malloc's
// defaults make most of them fresh: an allocation above 128 KiB (the bar rises to 32 MiB as
// such blocks are freed) is mapped on its own and unmapped when freed, freed memory at the
// heap's top above 128 KiB goes back to the system, and a second thread allocates from an
// arena of its own. This
//   - serves every allocation below kMmapThreshold (malloc's largest) from the heap, and keeps
//     up to kTrimThreshold free at its top instead of giving it back: memory freed is reused;
//   - has every thread allocate from that one heap (M_ARENA_MAX 1);
//   - grows the heap by kHugeHeap at once and advises it huge pages (MADV_HUGEPAGE, heeded
//     where transparent huge pages are enabled for advised memory: the common default), so
//     that its pages fault 2 MiB at a time. Untouched, it is address space only.
// Larger blocks are mapped as before (HugePageAllocator advises those of the mesh and the
// swapper). A heap that cannot grow so far (an address-space limit) is advised as far as it
// grew, and refused advice leaves 4 KiB pages: only speed differs. The environment variable
// MESHSWAP_MALLOC_DEFAULTS=1 leaves malloc as it is, to measure what this buys; so does a
// sanitizer's malloc, which takes no mallopt.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include <malloc.h>
#include <sys/mman.h>

#include "support/huge_pages.hpp"
#include "support/sanitizers.hpp"

namespace meshswap::swap {

inline constexpr bool kMallocIsGlibcs = !kAddressSanitizer;

inline constexpr std::size_t kMmapThreshold = std::size_t{32} << 20;
inline constexpr std::size_t kHugeHeap = std::size_t{256} << 20;
inline constexpr std::size_t kTrimThreshold = kHugeHeap + kMmapThreshold;  // the grown heap stays

inline void use_huge_page_heap() {
  const char* defaults = std::getenv("MESHSWAP_MALLOC_DEFAULTS");
  if (!kMallocIsGlibcs || (defaults != nullptr && defaults[0] == '1')) return;
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold));
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(kTrimThreshold));
  mallopt(M_ARENA_MAX, 1);
  // The heap grows by blocks below the threshold (a larger one would be mapped); freed, they
  // merge into its free top, which the trim threshold keeps.
  constexpr std::size_t kPiece = kMmapThreshold / 2;
  std::array<void*, kHugeHeap / kPiece> pieces{};
  std::uintptr_t low = UINTPTR_MAX, high = 0;
  for (void*& p : pieces) {
    p = std::malloc(kPiece - 4096);  // the chunk's header rounds it up to at most kPiece
    if (p == nullptr) break;
    low = std::min(low, reinterpret_cast<std::uintptr_t>(p));
    high = std::max(high, reinterpret_cast<std::uintptr_t>(p) + kPiece);
  }
  // Whole huge pages around the grown part: advice for addresses not mapped (below the
  // heap's start, above its break) is refused, and given to the rest.
  const std::uintptr_t begin = low / kHugePage * kHugePage, end = (high + kHugePage - 1) / kHugePage * kHugePage;
  if (high != 0) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  for (void* p : pieces) std::free(p);
}

}  // namespace meshswap::swap
