#pragma once
// The emitters: one per generated class, each a declaration (for the .glue.hpp) and its
// definitions (for the .glue.cpp), plus the two files around them.
#include <string>
#include <vector>

#include "code_writer.hpp"
#include "glue_model.hpp"

namespace meshswap::plugin {

// Shared spellings (emit_common.cpp).

/// The Api's parameter list: params, then (unless the single result is returned) one
/// out-parameter per result, each "Type name".
std::vector<std::string> api_parameters(const Method& method);
std::string api_return(const Method& method);
/// "<leading><return> <scope><name>(<params>)<tail>", wrapped to fit at `indent` columns.
std::string api_signature(const Method& method, const std::string& leading,
                          const std::string& scope, const std::string& tail, int indent);
/// The Api's arguments when forwarding a call: every parameter by name, capabilities moved.
std::vector<std::string> forwarded_arguments(const Method& method);
/// The call of `method` on `inner_` with forwarded_arguments, returning its value if any.
void emit_forwarded_call(CodeWriter& out, const Method& method);
std::string join(const std::vector<std::string>& items, const std::string& separator);

// The classes (emit_api.cpp, emit_stub.cpp, emit_skeleton.cpp, emit_counting.cpp,
// emit_forwarding.cpp).

void emit_api_class(CodeWriter& out, const Interface& interface);
void emit_stub_class(CodeWriter& out, const Interface& interface);
void emit_stub_definitions(CodeWriter& out, const Interface& interface);
void emit_skeleton_class(CodeWriter& out, const Interface& interface);
void emit_skeleton_definitions(CodeWriter& out, const Interface& interface);
void emit_counting_class(CodeWriter& out, const Interface& interface);
void emit_counting_definitions(CodeWriter& out, const Interface& interface);
void emit_forwarding_class(CodeWriter& out, const Interface& interface);

// The files (emit_files.cpp).

std::string emit_header(const FileModel& file);
std::string emit_source(const FileModel& file);

}  // namespace meshswap::plugin
