// use_huge_page_heap (swap/support/huge_page_heap.hpp): blocks below the threshold come from
// the heap, freed memory stays there for reuse, the heap is advised huge pages, every thread
// allocates from it, and MESHSWAP_MALLOC_DEFAULTS=1 leaves malloc as it was. Each case runs in a child process of its
// own (malloc's settings are the process's), which exits 0 when every check held.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <malloc.h>

#include "support/huge_page_heap.hpp"

namespace meshswap::swap {
namespace {

/// Exits the child: 0 when `held`, else 1 after saying what failed.
[[noreturn]] void exit_with(bool held, const char* what) {
  if (!held) std::fprintf(stderr, "failed: %s\n", what);
  std::exit(held ? 0 : 1);
}

/// A block of n bytes, touched so that it is really there.
void* touched_block(std::size_t n) {
  auto* p = static_cast<volatile char*>(std::malloc(n));
  if (p != nullptr) {
    p[0] = 1;
    p[n - 1] = 1;
  }
  return const_cast<char*>(p);
}

/// The mapping that holds `p`, from /proc/self/smaps: its first line (range, ..., name) and its
/// VmFlags line ("" when not found).
struct Mapping {
  std::string head, flags;
};
Mapping mapping_at(const void* p) {
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  std::ifstream smaps("/proc/self/smaps");
  Mapping found;
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin <= at && at < end;
      if (inside) found.head = line;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      found.flags = line;
      return found;
    }
  }
  return found;
}

bool transparent_huge_pages_can_be_advised() {
  std::ifstream enabled("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string setting;
  std::getline(enabled, setting);
  return setting.find("[always]") != std::string::npos || setting.find("[madvise]") != std::string::npos;
}

TEST(HugePageHeap, ABlockBelowTheThresholdComesFromTheHeap) {
  if (!kMallocIsGlibcs) GTEST_SKIP() << "the sanitizer's malloc is not glibc's";
  EXPECT_EXIT(
      {
        use_huge_page_heap();
        void* block = touched_block(4u << 20);  // mapped on its own by malloc's defaults
        exit_with(block != nullptr && mallinfo2().hblks == 0, "a 4 MiB block was mapped on its own");
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(HugePageHeap, FreedMemoryStaysInTheHeap) {
  if (!kMallocIsGlibcs) GTEST_SKIP() << "the sanitizer's malloc is not glibc's";
  EXPECT_EXIT(
      {
        use_huge_page_heap();
        const bool grown = mallinfo2().keepcost >= kHugeHeap / 2;  // the grown heap, free, kept
        std::free(touched_block(8u << 20));
        exit_with(grown && mallinfo2().keepcost >= (8u << 20), "the heap's free top was given back");
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(HugePageHeap, TheHeapIsAdvisedHugePages) {
  if (!kMallocIsGlibcs) GTEST_SKIP() << "the sanitizer's malloc is not glibc's";
  if (!transparent_huge_pages_can_be_advised()) GTEST_SKIP() << "this kernel takes no huge-page advice";
  EXPECT_EXIT(
      {
        use_huge_page_heap();
        void* block = touched_block(1u << 20);
        exit_with(mapping_at(block).flags.find(" hg") != std::string::npos, "the block's mapping is not advised huge pages");
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(HugePageHeap, AnotherThreadAllocatesFromTheSameHeap) {
  if (!kMallocIsGlibcs) GTEST_SKIP() << "the sanitizer's malloc is not glibc's";
  EXPECT_EXIT(
      {
        use_huge_page_heap();
        void* block = nullptr;
        std::thread([&] { block = touched_block(1u << 20); }).join();  // else: an arena of its own
        exit_with(mapping_at(block).head.find("[heap]") != std::string::npos, "another thread's block is not on the heap");
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(HugePageHeap, TheEnvironmentCanKeepMallocsDefaults) {
  if (!kMallocIsGlibcs) GTEST_SKIP() << "the sanitizer's malloc is not glibc's";
  EXPECT_EXIT(
      {
        setenv("MESHSWAP_MALLOC_DEFAULTS", "1", 1);
        use_huge_page_heap();
        void* block = touched_block(4u << 20);
        exit_with(block != nullptr && mallinfo2().hblks == 1, "malloc's defaults were changed");
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace meshswap::swap
