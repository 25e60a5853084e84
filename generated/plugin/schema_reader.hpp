#pragma once
// From capnp's schema of one requested file to the plugin's FileModel, refusing (PluginError)
// anything the glue does not support.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <capnp/schema-loader.h>
#include <capnp/schema.capnp.h>

#include "glue_model.hpp"

namespace meshswap::plugin {

/// Doc comments of the request's nodes, by node id (members: by index in the node's list).
struct NodeDocs {
  std::string doc;
  std::vector<std::string> members;
};
using SourceDocs = std::map<std::uint64_t, NodeDocs>;

SourceDocs read_source_docs(capnp::schema::CodeGeneratorRequest::Reader request);

FileModel read_file_model(const capnp::SchemaLoader& loader, const SourceDocs& docs,
                          capnp::schema::CodeGeneratorRequest::RequestedFile::Reader file);

}  // namespace meshswap::plugin
