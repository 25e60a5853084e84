#pragma once
// What a command is doing, on a terminal: one line on stderr, "reading in.msh...", rewritten
// by each step and by the swap's progress, and cleared before anything else goes to stderr.
// Where stderr is not a terminal (a file, a pipe) nothing is written: it gets the results only.
#include <string>

namespace meshswap::cli {

/// Shows `what` (a step just begun), followed by "...", in place of the line shown before.
void show_step(const std::string& what);
/// Shows `text` (how far a step has come) in place of the line shown before.
void show_status(const std::string& text);
/// Clears the line shown (nothing if none is or stderr is no terminal).
void clear_step();

}  // namespace meshswap::cli
