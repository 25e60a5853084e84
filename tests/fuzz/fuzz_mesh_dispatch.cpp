// The generated MeshSkeleton over DbMesh, fed a sequence of calls built from the input and
// sent through capnp's typeless request API on the skeleton's (local) capability:
//
//   byte 0        bit 0: the mesh, 0 the unit square (2D), 1 the unit cube (3D)
//   then, per call: method byte (mod kMeshMethods + 4: the Mesh methods, then 4 that do not exist),
//                   word count byte (mod 65), that many 8-byte words: a one-segment capnp
//                   message whose root is the params struct (any shape: a struct of the wrong
//                   size, a list, a capability, out-of-bounds pointers...)
//
// Each input starts from the pristine mesh (see fuzz_mesh_fixture.hpp), and its calls share
// it (handles made by one call are valid in the next). Params that capnp cannot copy into a request are skipped: the client would
// refuse them before sending. Mesh.load and Mesh.save are skipped (they name files).
// A failed streamCavities ends the sequence: capnp fails every later call with its exception.
// Oracles: every call either returns or fails with a FAILED kj::Exception (an ApiError, or
// capnp's own schema-mismatch error), UNIMPLEMENTED for the methods that do not exist; an
// ApiError of code failure (22) is a std::exception that escaped DbMesh; and after the
// calls the database is still a valid mesh (fuzz::structural_problems is empty:
// conformity, orientation, adjacency; classification may lag behind, see there).
#include <capnp/message.h>
#include <capnp/serialize.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_mesh_fixture.hpp"
#include "runtime/wire_error.hpp"

namespace {
using namespace meshswap;

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_mesh_dispatch: %s\n", what.c_str());
  std::abort();
}

void check_error(const kj::Exception& e, std::uint16_t method) {
  const std::string description(e.getDescription().cStr());
  const auto name = method < fuzz::kMeshMethods ? std::string(idl::glue::kMeshMethodNames[method]) : "#" + std::to_string(method);
  if (method >= fuzz::kMeshMethods) {
    if (e.getType() != kj::Exception::Type::UNIMPLEMENTED) finding(name + ": not UNIMPLEMENTED: " + description);
    return;
  }
  if (e.getType() != kj::Exception::Type::FAILED) finding(name + ": exception not FAILED: " + description);
  if (const auto api = glue::decode_api_error(description); api && api->code == 22)
    finding(name + ": a std::exception escaped the Api: " + api->message);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  kj::WaitScope& wait = fuzz::wait_scope();
  fuzz::ServedMesh served(data[0] & 1 ? 3 : 2);
  std::size_t pos = 1;
  std::vector<std::uint64_t> words;  // capnp::word is not copyable: its storage
  while (pos + 2 <= size) {
    const auto method = static_cast<std::uint16_t>(data[pos] % (fuzz::kMeshMethods + 4));
    const std::size_t count = data[pos + 1] % 65;
    pos += 2;
    words.assign(count, 0);
    const std::size_t bytes = std::min(count * sizeof(std::uint64_t), size - pos);
    if (bytes) std::memcpy(words.data(), data + pos, bytes);
    pos += bytes;
    if (fuzz::is_file_method(method)) continue;

    capnp::ReaderOptions options;
    options.traversalLimitInWords = 1 << 16;
    options.nestingLimit = 16;
    const kj::ArrayPtr<const capnp::word> segment(reinterpret_cast<const capnp::word*>(words.data()), words.size());
    capnp::SegmentArrayMessageReader params(kj::arrayPtr(&segment, 1), options);
    // Sized for the params (the copy below needs no more), not capnp's default first segment
    // of 8 KiB, zeroed for every call.
    auto request = served.client.typelessRequest(capnp::typeId<idl::Mesh>(), method,
                                                 capnp::MessageSize{count + 8, 0});
    try {
      request.set(params.getRoot<capnp::AnyPointer>());  // a deep copy: validates every pointer
    } catch (const kj::Exception&) {
      continue;  // malformed params: the caller's capnp refuses them before sending
    }
    try {
      request.send().wait(wait);
    } catch (const kj::Exception& e) {
      check_error(e, method);
      if (fuzz::is_streaming_method(method)) break;  // every later call fails the same way
    }
  }
  const auto problems = fuzz::structural_problems(served.impl->instance().db());
  if (!problems.empty()) finding("the database is invalid after the calls: " + problems.front());
  return 0;
}
