// capnpc-meshswap: a Cap'n Proto compiler plugin. For each requested schema foo.capnp it
// writes foo.glue.hpp and foo.glue.cpp into the current directory (capnp runs a plugin in its
// output directory): per interface X, XApi, XStub, XSkeleton, kXMethodNames, XCounting and XForwarding.
// The rules are in README.md beside this file.
//
//   capnp compile -o capnpc-c++:out -o capnpc-meshswap:out foo.capnp
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <capnp/schema-loader.h>
#include <capnp/schema.capnp.h>
#include <capnp/serialize.h>
#include <kj/exception.h>

#include "emit.hpp"
#include "plugin_error.hpp"
#include "schema_reader.hpp"

namespace meshswap::plugin {
namespace {

void write_file(const std::string& path, const std::string& text) {
  const std::filesystem::path file(path);
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw PluginError(path + ": cannot write the file");
}

void generate(capnp::schema::CodeGeneratorRequest::Reader request) {
  capnp::SchemaLoader loader;
  for (auto node : request.getNodes()) loader.load(node);
  const SourceDocs docs = read_source_docs(request);
  for (auto requested : request.getRequestedFiles()) {
    const FileModel file = read_file_model(loader, docs, requested);
    write_file(file.header_path, emit_header(file));
    write_file(file.source_path, emit_source(file));
  }
}

}  // namespace
}  // namespace meshswap::plugin

int main() {
  try {
    capnp::ReaderOptions options;
    options.traversalLimitInWords = std::uint64_t{1} << 30;  // as capnpc-c++: big schemas
    capnp::StreamFdMessageReader message(STDIN_FILENO, options);
    meshswap::plugin::generate(message.getRoot<capnp::schema::CodeGeneratorRequest>());
    return 0;
  } catch (const meshswap::plugin::PluginError& error) {
    std::cerr << "capnpc-meshswap: " << error.what() << '\n';
  } catch (const kj::Exception& error) {
    std::cerr << "capnpc-meshswap: " << error.getDescription().cStr() << '\n';
  } catch (const std::exception& error) {
    std::cerr << "capnpc-meshswap: " << error.what() << '\n';
  }
  return 1;
}
