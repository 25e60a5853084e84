#include "terminal_steps.hpp"

#include <unistd.h>

#include <cstdio>

namespace meshswap::cli {

void show_step(const std::string& what) {
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K%s...", what.c_str());
}

void clear_step() {
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");
}

}  // namespace meshswap::cli
