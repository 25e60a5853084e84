// meshswap: the command line. Maps every error to its exit code and a one-line message on
// stderr that names the file or call and the reason.
#include <cstring>
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "failure.hpp"
#include "support/huge_page_heap.hpp"

namespace {

constexpr const char* kCommandsHelp = R"(usage: meshswap COMMAND [ARGS] [--help]

Improves triangle and tetrahedral meshes by swapping (vertices never move).

commands:
  stats FILE [--json]                  counts and quality of a mesh
  generate KIND OUT [--seed N] ...     the paper's test meshes: hole, circle, random-cube
  swap IN OUT [--criterion C,...] ...  improve a mesh by swapping

'meshswap COMMAND --help' tells more. exit codes: 0 ok, 2 usage, 3 bad input, 4 the mesh
server died or could not be reached.
)";

int dispatch(int argc, char** argv) {
  using namespace meshswap::cli;
  if (argc < 2) {
    std::cerr << kCommandsHelp;
    return kUsage;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    std::cout << kCommandsHelp;
    return kOk;
  }
  if (command == "stats") return run_stats(argc, argv);
  if (command == "generate") return run_generate(argc, argv);
  if (command == "swap") return run_swap(argc, argv);
  throw UsageError("unknown command '" + command + "'");
}

}  // namespace

int main(int argc, char** argv) {
  meshswap::swap::use_huge_page_heap();
  try {
    return dispatch(argc, argv);
  } catch (...) {
    return meshswap::cli::exit_code_of_failure("meshswap");
  }
}
