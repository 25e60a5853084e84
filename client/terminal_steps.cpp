#include "terminal_steps.hpp"

#include <unistd.h>

#include <cstdio>

namespace meshswap::cli {

void show_status(const std::string& text) {
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K%s", text.c_str());
}

void show_step(const std::string& what) { show_status(what + "..."); }

void clear_step() {
  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\r\033[K");
}

}  // namespace meshswap::cli
