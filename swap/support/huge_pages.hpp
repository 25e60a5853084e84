#pragma once
// HugePageAllocator: an allocator for the large arrays read at random (the mesh's cells,
// facets and facet index; the swapper's per-entity values and queue).
//
// An allocation of kHugePage bytes or more is aligned to kHugePage and advised to the kernel
// as huge-page memory (madvise MADV_HUGEPAGE), where transparent huge pages are enabled for
// advised memory only (the common default). One TLB entry then covers 2 MiB instead of
// 4 KiB: at 10^6 tets and more, a swap's random reads otherwise miss the TLB too, and each
// miss walks page tables that are no longer in cache. Where the kernel has no huge pages the
// advice is ignored, and the memory is ordinary memory. Smaller allocations come from
// operator new.
#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include <sys/mman.h>

namespace meshswap::swap {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

template <typename T>
struct HugePageAllocator {
  using value_type = T;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
    ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint: refused advice leaves ordinary pages
    return static_cast<T*>(p);
  }

  // n is the count allocate() was given (the allocator requirements), so it picks the same way.
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kHugePage) {
      ::operator delete(p);
    } else {
      std::free(p);
    }
  }

  friend bool operator==(const HugePageAllocator&, const HugePageAllocator&) { return true; }
};

/// A vector whose storage, once large, sits on huge pages (HugePageAllocator).
template <typename T>
using LargeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace meshswap::swap
