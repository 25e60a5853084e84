// XForwarding: an XApi that forwards every call to another XApi, for a decorator that changes
// a few calls and passes the rest on (it derives and overrides those). Defined in the header.
#include "emit.hpp"

namespace meshswap::plugin {

void emit_forwarding_class(CodeWriter& out, const Interface& interface) {
  const std::string name = interface.glue_name + "Forwarding";
  const std::string api = interface.glue_name + "Api";
  out.line("/// Forwards every " + api + " call to `inner`: the base of a decorator that overrides the\n"
           "/// calls it changes.");
  out.open("class " + name + " : public " + api + " {");
  out.access("public");
  out.line("explicit " + name + "(" + api + "& inner) : inner_(inner) {}");
  for (const Method& method : interface.all_methods) {
    out.line();
    out.open(api_signature(method, "", "", " override {", out.column()));
    emit_forwarded_call(out, method);
    out.close();
  }
  out.line();
  out.access("protected");
  out.line(api + "& inner_;");
  out.close("};");
}

}  // namespace meshswap::plugin
