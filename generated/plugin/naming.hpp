#pragma once
// C++ spellings: capnp-generated names, glue names, file names.
#include <string>
#include <string_view>

#include <capnp/schema-loader.h>
#include <capnp/schema.h>

namespace meshswap::plugin {

/// capnp's accessor spelling: the first letter upper-cased ("getEntAdj" -> "GetEntAdj").
std::string title_case(std::string_view name);

bool is_cxx_keyword(std::string_view name);

/// A name usable as a C++ identifier: keywords get a trailing underscore ("mutable_").
std::string cxx_identifier(std::string_view name);

/// The $Cxx.namespace of a file node, "" when absent.
std::string cxx_namespace(const capnp::Schema& file);

/// The file node a node is declared in.
capnp::Schema file_of(const capnp::SchemaLoader& loader, const capnp::Schema& node);

/// The capnp-generated C++ type of a node: "::a::b::Outer::Inner".
std::string capnp_cxx_type(const capnp::SchemaLoader& loader, const capnp::Schema& node);

/// The node's scopes below its file, joined: "OuterInner" (glue class prefix).
std::string glue_name(const capnp::SchemaLoader& loader, const capnp::Schema& node);

/// The glue namespace of a file: "<ns>::glue", "glue" when the file has no namespace.
std::string glue_namespace(const capnp::Schema& file);

/// "::<glue namespace>::<glue name>" for a node.
std::string glue_qualified(const capnp::SchemaLoader& loader, const capnp::Schema& node);

/// "foo.capnp" -> "foo" (names not ending in .capnp are kept whole).
std::string schema_stem(std::string_view schema_name);

/// The last path component.
std::string base_name(std::string_view path);

}  // namespace meshswap::plugin
