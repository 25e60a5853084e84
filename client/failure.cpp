#include "failure.hpp"

#include <iostream>
#include <stdexcept>

#include "cli_args.hpp"
#include "commands.hpp"
#include "db/error.hpp"
#include "io/gmsh_session.hpp"
#include "io/mesh_file_error.hpp"
#include "remote_run.hpp"
#include "runtime/api_error.hpp"
#include "terminal_steps.hpp"

namespace meshswap::cli {

int exit_code_of_failure(std::string_view program, bool say_it) {
  clear_step();
  auto say = [&](std::string_view what) {
    if (say_it) std::cerr << program << ": " << what << "\n";
  };
  try {
    throw;
  } catch (const UsageError& e) {
    say(e.what());
    return kUsage;
  } catch (const io::MeshFileError& e) {
    say(e.what());
    return kBadInput;
  } catch (const db::DbError& e) {
    say(e.what());
    return kBadInput;
  } catch (const glue::ApiError& e) {  // the mesh server refused a call (a bad file, say)
    say(e.what());
    return kBadInput;
  } catch (const glue::PeerGone& e) {
    say(std::string("the mesh server went away: ") + e.what());
    return kServerGone;
  } catch (const ServerUnreachable& e) {
    say(e.what());
    return kServerGone;
  } catch (const io::GmshUnavailable& e) {  // an installation without gmsh's plugin or libraries
    say(std::string("gmsh is needed here, and ") + e.what());
    return kInternalError;
  } catch (const std::exception& e) {
    say(std::string("internal error: ") + e.what());
    return kInternalError;
  }
}

}  // namespace meshswap::cli
