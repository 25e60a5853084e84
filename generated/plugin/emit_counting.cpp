// XCounting: an XApi that forwards every call to another XApi and counts, per method, the
// calls and the seconds they took. kXMethodNames lists the methods in stats() order.
#include "emit.hpp"

namespace meshswap::plugin {
namespace {

std::string counting_name(const Interface& interface) { return interface.glue_name + "Counting"; }

std::string names_constant(const Interface& interface) {
  return "k" + interface.glue_name + "MethodNames";
}

std::string method_count(const Interface& interface) {
  return std::to_string(interface.all_methods.size());
}

void emit_method_names(CodeWriter& out, const Interface& interface) {
  std::vector<std::string> quoted;
  for (const Method& method : interface.all_methods) quoted.push_back('"' + method.idl_name + '"');
  out.line("/// The methods of " + interface.glue_name + "Api, its bases' first: the order of " +
           counting_name(interface) + "::stats().");
  out.line(wrap_list("inline constexpr std::array<std::string_view, " + method_count(interface) +
                         "> " + names_constant(interface) + " = {",
                     quoted, "};", 0));
}

void emit_counting_method(CodeWriter& out, const Interface& interface, const Method& method,
                          std::size_t index) {
  out.open(api_signature(method, "", counting_name(interface) + "::", " {", 0));
  out.line("const runtime::CallTimer timer(stats_[" + std::to_string(index) + "]);");
  emit_forwarded_call(out, method);
  out.close();
}

}  // namespace

void emit_counting_class(CodeWriter& out, const Interface& interface) {
  const std::string name = counting_name(interface);
  const std::string api = interface.glue_name + "Api";
  emit_method_names(out, interface);
  out.line();
  out.line("/// Forwards each " + api + " call to `inner`, counting the calls and their time per "
           "method\n/// (steady_clock; a call that throws counts too).");
  out.open("class " + name + " final : public " + api + " {");
  out.access("public");
  out.line("explicit " + name + "(" + api + "& inner);");
  out.line();
  out.line("/// One entry per method, in " + names_constant(interface) + " order.");
  out.line("std::span<const ::meshswap::glue::CallStats> stats() const { return stats_; }");
  out.line("/// Zero calls and seconds.");
  out.line("void reset();");
  if (!interface.all_methods.empty()) out.line();
  for (const Method& method : interface.all_methods) {
    out.line(api_signature(method, "", "", " override;", out.column()));
  }
  out.line();
  out.access("private");
  out.line(api + "& inner_;");
  out.line("std::array<::meshswap::glue::CallStats, " + method_count(interface) + "> stats_;");
  out.close("};");
}

void emit_counting_definitions(CodeWriter& out, const Interface& interface) {
  const std::string name = counting_name(interface);
  out.open(name + "::" + name + "(" + interface.glue_name + "Api& inner) : inner_(inner) {");
  out.line("std::size_t index = 0;");
  out.line("for (runtime::CallStats& stats : stats_) stats.name = " + names_constant(interface) +
           "[index++];");
  out.close();
  out.line();
  out.open("void " + name + "::reset() {");
  out.line("for (runtime::CallStats& stats : stats_) stats = runtime::CallStats{stats.name};");
  out.close();
  for (std::size_t index = 0; index < interface.all_methods.size(); ++index) {
    out.line();
    emit_counting_method(out, interface, interface.all_methods[index], index);
  }
}

}  // namespace meshswap::plugin
