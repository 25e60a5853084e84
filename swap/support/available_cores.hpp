#pragma once
// available_cores(): the processors this process may run on (its CPU affinity), at least 1;
// what `--threads all` and io's own threads count, rather than every processor the machine has.
#include <algorithm>

#include <sched.h>

namespace meshswap::swap {

inline unsigned available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 1;
  return static_cast<unsigned>(std::max(CPU_COUNT(&set), 1));
}

}  // namespace meshswap::swap
