// The generated MeshSkeleton over DbMesh behind capnp's two-party RPC server, as
// meshswap-server serves it, fed the input as the raw byte stream a client would send:
// framed capnp messages (segment table, segments) of capnp's rpc.capnp protocol
// (Bootstrap, Call, Finish, Release, ...), over an in-memory pipe. The server's replies are
// read and dropped; the input is followed by end-of-stream; the event loop then runs until
// nothing is left to do. Unlike fuzz_mesh_dispatch, the params reach the skeleton exactly as
// the bytes say (never copied, so never validated by a client first).
//
// Calls of Mesh.load and Mesh.save (they name files) are kept out: an input whose frames,
// parsed as the server parses them, call either is rejected before it is sent.
// Oracles: no crash, no sanitizer report, no hang (libFuzzer's -timeout), bounded memory
// (-rss_limit_mb), and the database is still a valid mesh afterwards (structural_problems).
#include <capnp/rpc-twoparty.h>
#include <capnp/rpc.capnp.h>
#include <capnp/serialize.h>
#include <kj/async-io.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_mesh_fixture.hpp"

namespace {
using namespace meshswap;

capnp::ReaderOptions wire_options() {
  capnp::ReaderOptions options;
  options.traversalLimitInWords = 1 << 20;
  return options;
}

/// Whether any frame the server would read calls Mesh.load or Mesh.save. A frame this
/// cannot read ends the stream for the server too: cut short, the input ends inside it;
/// malformed, the server aborts the connection there. The frames are parsed in place from an
/// aligned copy (FlatArrayMessageReader), not with InputStreamMessageReader, whose destructor
/// logs (with a stack trace) every frame the input cuts short.
bool calls_file_method(const std::uint8_t* data, std::size_t size) {
  static std::vector<std::uint64_t> storage;  // capnp::word is not copyable; reused across inputs
  storage.assign((size + sizeof(capnp::word) - 1) / sizeof(capnp::word), 0);
  if (size) std::memcpy(storage.data(), data, size);
  const auto* words = reinterpret_cast<const capnp::word*>(storage.data());
  std::size_t at = 0;  // in words
  while (at * sizeof(capnp::word) < size) {
    const kj::ArrayPtr<const capnp::word> rest(words + at, storage.size() - at);
    const std::size_t frame = capnp::expectedSizeInWordsFromPrefix(rest);
    if ((at + frame) * sizeof(capnp::word) > size) return false;  // the input ends inside the frame
    try {
      capnp::FlatArrayMessageReader reader(rest.slice(0, frame), wire_options());
      const auto message = reader.getRoot<capnp::rpc::Message>();
      if (message.which() == capnp::rpc::Message::CALL) {
        const auto call = message.getCall();
        if (call.getInterfaceId() == capnp::typeId<idl::Mesh>() && fuzz::is_file_method(call.getMethodId())) return true;
      }
    } catch (const kj::Exception&) {
      return false;
    }
    at += frame;
  }
  return false;
}

kj::Promise<void> drain(kj::AsyncIoStream& stream, kj::byte* buffer, std::size_t size) {
  return stream.tryRead(buffer, 1, size).then([&stream, buffer, size](std::size_t n) -> kj::Promise<void> {
    if (n == 0) return kj::READY_NOW;
    return drain(stream, buffer, size);
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (calls_file_method(data, size)) return -1;
  kj::WaitScope& wait = fuzz::wait_scope();
  fuzz::ServedMesh served(3);
  {
    auto pipe = kj::newTwoWayPipe();
    capnp::TwoPartyVatNetwork network(*pipe.ends[0], capnp::rpc::twoparty::Side::SERVER, wire_options());
    auto rpc = capnp::makeRpcServer(network, served.client);
    kj::AsyncIoStream& client = *pipe.ends[1];
    kj::byte buffer[4096];
    auto replies = drain(client, buffer, sizeof buffer).eagerlyEvaluate([](kj::Exception&&) {});
    auto sent = client.write(data, size).then([&client] { client.shutdownWrite(); }).eagerlyEvaluate([](kj::Exception&&) {});
    wait.poll();
  }
  wait.poll();
  const auto problems = fuzz::structural_problems(served.impl->instance().db());
  if (!problems.empty()) {
    std::fprintf(stderr, "fuzz_rpc_wire: the database is invalid after the calls: %s\n", problems.front().c_str());
    std::abort();
  }
  return 0;
}
