// operator new of the test executable that links this file, watched: the largest request
// since the last reset (see test_huge_counts.cpp). In a file of its own so that no caller
// inlines the pairing of malloc and free.
#include <atomic>
#include <cstdlib>
#include <new>

namespace meshswap::io::test {
namespace {
std::atomic<std::size_t> largest{0};
}
std::size_t largest_new_request() { return largest.load(); }
void reset_largest_new_request() { largest = 0; }
}  // namespace meshswap::io::test

void* operator new(std::size_t n) {
  std::size_t seen = meshswap::io::test::largest.load(std::memory_order_relaxed);
  while (n > seen && !meshswap::io::test::largest.compare_exchange_weak(seen, n, std::memory_order_relaxed)) {
  }
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too, so that every allocation is watched and each pairs with the delete
// above (a library allocating with these and freeing with the plain delete would mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(n);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
