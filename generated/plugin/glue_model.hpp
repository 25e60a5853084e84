#pragma once
// The plugin's view of a schema file: only what the emitters need, already in C++ spelling.
// Built (and checked) by schema_reader; every emitter reads it, none touches capnp's schema.
#include <string>
#include <vector>

namespace meshswap::plugin {

enum class ValueKind { scalar, enumeration, text, data, list, capability };

struct ValueType {
  ValueKind kind = ValueKind::scalar;
  std::string element;      // scalar, enum, or list element type: "std::int32_t", "::a::b::Color"
  std::string capnp_type;   // capability: the capnp interface, "::a::b::Y"
  std::string glue_type;    // capability: the glue prefix, "::a::b::glue::Y" (+ Api/Stub/Skeleton)
};

struct Field {
  std::string idl_name;     // as in the schema
  std::string cxx_name;     // the C++ parameter name (keyword-escaped; results renamed on clash)
  std::string accessor;     // capnp's accessor suffix: get<accessor>(), init<accessor>(n), ...
  ValueType type;
};

struct Method {
  std::string idl_name;       // also the name of the Api member function
  std::string title;          // capnp's <title>Context and the like
  std::string call_name;      // "Interface.method", for messages
  std::string capnp_interface;  // the declaring interface, "::a::b::X"
  std::string doc;
  std::vector<Field> params;
  std::vector<Field> results;
  /// `-> stream`: no results; the stub sends it without waiting (runtime/stream_calls.hpp).
  bool streaming = false;

  /// Exactly one result, and a scalar, enum or capability: it is the return value.
  bool returns_value() const {
    return results.size() == 1 && (results[0].type.kind == ValueKind::scalar ||
                                   results[0].type.kind == ValueKind::enumeration ||
                                   results[0].type.kind == ValueKind::capability);
  }
};

struct Interface {
  std::string idl_name;
  std::string glue_name;     // the glue classes' prefix: nested scopes joined ("OuterInner")
  std::string capnp_type;    // "::a::b::X"
  std::string doc;
  std::vector<std::string> bases;       // direct bases' glue prefixes, "::a::b::glue::Base"
  std::vector<Method> own_methods;      // the Api's pure virtuals, in declaration order
  std::vector<Method> all_methods;      // bases' (depth first, each once), then own
  bool serves_in_fibers = false;        // some method receives a capability
  bool has_streaming = false;           // some method is `-> stream`
};

struct FileModel {
  std::string schema_name;         // as capnp names the requested file: "sub/foo.capnp"
  std::string glue_namespace;      // "a::b::glue"
  std::string capnp_header;        // "foo.capnp.h" (beside the glue files)
  std::string header_path;         // "sub/foo.glue.hpp" (written in the output directory)
  std::string source_path;         // "sub/foo.glue.cpp"
  std::string header_include;      // "foo.glue.hpp" (as the source includes it)
  std::vector<std::string> imported_glue_headers;  // of the imports whose interfaces are used
  std::vector<Interface> interfaces;  // a file's bases before the interfaces that extend them
};

}  // namespace meshswap::plugin
