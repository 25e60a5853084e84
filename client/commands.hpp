#pragma once
// The meshswap subcommands. Each takes main's argv from its own name on and returns the exit
// code; errors propagate as exceptions that main maps to exit codes.
namespace meshswap::cli {

enum ExitCode : int { kOk = 0, kInternalError = 1, kUsage = 2, kBadInput = 3, kServerGone = 4 };

int run_stats(int argc, char** argv);
int run_generate(int argc, char** argv);
int run_swap(int argc, char** argv);

}  // namespace meshswap::cli
