#pragma once
// The remote linkage: the swap runs here, on a mesh a meshswap-server holds, through the
// generated Stubs over a socket. The server reads IN and writes OUT (paths are made absolute:
// it shares this machine's file system, not necessarily its working directory).
#include <optional>
#include <stdexcept>
#include <string>

#include "swap_run.hpp"
#include "views/api_mesh.hpp"

namespace meshswap::cli {

/// The server could not be reached or started (exit code 4, like a server that dies).
class ServerUnreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RemoteTarget {
  std::optional<std::string> connect;  // unix:PATH, tcp:[HOST:]PORT
  bool spawn = false;                  // or start a meshswap-server of our own
  std::string save_options;            // Mesh.save's options for OUT ("" or "format=F")
  std::string db = "ours";             // the spawned server's database (its --db)
  int dim = 3;                         // the mesh's dimension (Service.newMesh's)
};

SwapRun run_remote(const std::string& in, const std::string& out, const RemoteTarget& target,
                   const ApiCalls& how, const SwapPlan& plan, const ProgressReport& progress = {});

}  // namespace meshswap::cli
