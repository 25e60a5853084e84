// XApi: the plain C++ interface of X. One pure virtual per method X declares; X's bases are
// virtual bases, so an Api reached along two paths of `extends` is one subobject.
#include "emit.hpp"

namespace meshswap::plugin {
namespace {

std::string api_class_head(const Interface& interface) {
  std::vector<std::string> bases;
  for (const std::string& base : interface.bases) bases.push_back("public virtual " + base + "Api");
  std::string head = "class " + interface.glue_name + "Api";
  if (!bases.empty()) head += " : " + join(bases, ", ");
  return head + " {";
}

}  // namespace

void emit_api_class(CodeWriter& out, const Interface& interface) {
  out.doc(interface.doc);
  out.open(api_class_head(interface));
  out.access("public");
  out.line("virtual ~" + interface.glue_name + "Api() = default;");
  for (const Method& method : interface.own_methods) {
    out.line();
    out.doc(method.doc);
    out.line(api_signature(method, "virtual ", "", " = 0;", out.column()));
  }
  out.close("};");
}

}  // namespace meshswap::plugin
