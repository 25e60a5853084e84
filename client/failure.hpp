#pragma once
// The exception being handled, as an exit code (commands.hpp) and a one-line message on stderr
// that names the file or call and the reason: the last word of meshswap and meshswap-mpi.
#include <string_view>

namespace meshswap::cli {

/// Call inside a catch block: clears the terminal's step line, says the error on stderr after
/// "program: " (unless `say` is false: a process of several that fail alike, not the one that
/// speaks for them), and returns its exit code.
int exit_code_of_failure(std::string_view program, bool say = true);

}  // namespace meshswap::cli
