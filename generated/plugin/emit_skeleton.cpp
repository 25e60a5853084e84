// XSkeleton: a capnp X::Server over an XApi. Each call reads its params, calls the Api and
// writes its results. Interfaces that receive capabilities are served on fibers (so the Api
// may call the received stubs back), all others directly, with reusable work arrays.
#include "emit.hpp"
#include "type_mapping.hpp"

namespace meshswap::plugin {
namespace {

std::string skeleton_name(const Interface& interface) { return interface.glue_name + "Skeleton"; }

bool is_buffer(const Field& field) {
  return field.type.kind == ValueKind::text || field.type.kind == ValueKind::data ||
         field.type.kind == ValueKind::list;
}

/// The member reused, call after call, by a buffer param or result of a direct skeleton.
std::string work_member(const Method& method, const Field& field) {
  return method.idl_name + "_" + field.cxx_name + "_";
}

std::string context_type(const Interface& interface, const Method& method) {
  const std::string context = method.title + "Context";
  if (method.capnp_interface == interface.capnp_type) return context;
  return method.capnp_interface + "::Server::" + context;
}

void read_param(CodeWriter& out, const Interface& interface, const Method& method,
                const Field& param) {
  const std::string declared = "const " + api_param_type(param.type) + " " + param.cxx_name;
  const std::string get = "params_.get" + param.accessor + "()";
  switch (param.type.kind) {
    case ValueKind::scalar:
    case ValueKind::enumeration: out.line(declared + " = " + get + ";"); return;
    case ValueKind::text: out.line(declared + " = runtime::view_text(" + get + ");"); return;
    case ValueKind::data: out.line(declared + " = runtime::view_bytes(" + get + ");"); return;
    case ValueKind::list: {
      std::string work = work_member(method, param);
      if (interface.serves_in_fibers) {
        work = "work_" + param.cxx_name;
        out.line(held_type(param.type) + " " + work + ";");
      }
      out.line(wrap_list(declared + " = runtime::read_list(", {get, work}, ");", out.column()));
      return;
    }
    case ValueKind::capability:
      out.line(wrap_choice(held_type(param.type) + " " + param.cxx_name + " = params_.has" +
                               param.accessor + "()",
                           "runtime::api_for<" + param.type.glue_type + "Skeleton, " +
                               param.type.glue_type + "Stub>(" + get + ", wait_)",
                           "nullptr", out.column()) + ";");
      return;
  }
}

/// The variable an out-parameter of the Api call refers to.
void declare_result(CodeWriter& out, const Interface& interface, const Method& method,
                    const Field& result) {
  const std::string held = held_type(result.type);
  if (!is_buffer(result)) {
    out.line(held + " " + result.cxx_name + (result.type.kind == ValueKind::capability ? ";" : "{};"));
  } else if (interface.serves_in_fibers) {
    out.line(held + " " + result.cxx_name + ";");
  } else {
    out.line(held + "& " + result.cxx_name + " = " + work_member(method, result) + ";");
  }
}

void write_result(CodeWriter& out, const Field& result) {
  const std::string& name = result.cxx_name;
  const std::string init = "results_.init" + result.accessor + "(runtime::size_of(" + name + "))";
  switch (result.type.kind) {
    case ValueKind::scalar:
    case ValueKind::enumeration: out.line("results_.set" + result.accessor + "(" + name + ");"); return;
    case ValueKind::text: out.line("runtime::write_text(" + init + ", " + name + ");"); return;
    case ValueKind::data: out.line("runtime::write_bytes(" + init + ", " + name + ");"); return;
    case ValueKind::list: out.line("runtime::write_list(" + init + ", " + name + ");"); return;
    case ValueKind::capability:
      out.open("if (" + name + ") {");
      out.line(wrap_list("results_.set" + result.accessor + "(",
                         {"runtime::capability_for<" + result.type.glue_type + "Skeleton, " +
                          result.type.glue_type + "Stub>(std::move(" + name + "), wait_)"},
                         ");", out.column()));
      out.close();
      return;
  }
}

void call_impl(CodeWriter& out, const Method& method, int indent) {
  const std::string call = "impl_->" + method.idl_name + "(";
  if (!method.returns_value()) {
    out.line(wrap_list(call, forwarded_arguments(method), ");", indent));
    return;
  }
  const Field& result = method.results[0];
  const bool movable = result.type.kind == ValueKind::capability;
  const std::string declared =
      (movable ? "" : "const ") + held_type(result.type) + " " + result.cxx_name + " = ";
  out.line(wrap_list(declared + call, forwarded_arguments(method), ");", indent));
}

void emit_skeleton_method(CodeWriter& out, const Interface& interface, const Method& method) {
  const bool uses_context = !method.params.empty() || !method.results.empty();
  out.open("kj::Promise<void> " + skeleton_name(interface) + "::" + method.idl_name + "(" +
           context_type(interface, method) + (uses_context ? " context_" : "") + ") {");
  if (interface.serves_in_fibers) {
    out.open(std::string("return runtime::serve_in_fiber(") +
             (uses_context ? "[this, context_]() mutable {" : "[this]() mutable {"));
  } else {
    out.open("return runtime::serve_now([&] {");
  }
  if (!method.params.empty()) out.line("const auto params_ = context_.getParams();");
  for (const Field& param : method.params) read_param(out, interface, method, param);
  if (!method.returns_value()) {
    for (const Field& result : method.results) declare_result(out, interface, method, result);
  }
  call_impl(out, method, out.column());
  if (!method.results.empty()) out.line("auto results_ = context_.getResults();");
  for (const Field& result : method.results) write_result(out, result);
  out.close("});");
  out.close();
}

/// Members for the list params and the Text, Data and list results of every method.
void declare_work_members(CodeWriter& out, const Interface& interface) {
  bool first = true;
  const auto declare = [&](const Method& method, const Field& field) {
    if (first) out.line("// Work arrays: reused, since a call served directly ends before the next starts.");
    first = false;
    out.line(held_type(field.type) + " " + work_member(method, field) + ";");
  };
  for (const Method& method : interface.all_methods) {
    for (const Field& param : method.params) {
      if (param.type.kind == ValueKind::list) declare(method, param);
    }
    for (const Field& result : method.results) {
      if (is_buffer(result)) declare(method, result);
    }
  }
}

}  // namespace

void emit_skeleton_class(CodeWriter& out, const Interface& interface) {
  const std::string name = skeleton_name(interface);
  out.line("/// Serves an implementation of " + interface.glue_name + "Api as a Cap'n Proto " +
           interface.idl_name + ": each call reads\n/// its params, calls the Api and writes its "
           "results.");
  if (interface.serves_in_fibers) {
    out.line("/// Calls are served on fibers, since the interface receives capabilities: the Api may "
             "call\n/// through stubs (those received, too); other calls may run while it waits.");
  } else {
    out.line("/// Calls are served directly, on the event loop, one at a time: the Api must not "
             "wait, so\n/// it may not call through stubs.");
  }
  out.open("class " + name + " final : public " + interface.capnp_type + "::Server {");
  out.access("public");
  out.line("explicit " + name + "(std::shared_ptr<" + interface.glue_name +
           "Api> impl, kj::WaitScope* wait = nullptr);");
  out.line("/// The implementation served (what a capability of this process's own unwraps to).");
  out.line("const std::shared_ptr<" + interface.glue_name + "Api>& impl() const { return impl_; }");
  if (!interface.all_methods.empty()) {
    out.line();
    out.access("protected");
  }
  for (const Method& method : interface.all_methods) {
    out.line("kj::Promise<void> " + method.idl_name + "(" + context_type(interface, method) +
             " context) override;");
  }
  out.line();
  out.access("private");
  out.line("std::shared_ptr<" + interface.glue_name + "Api> impl_;");
  out.line("// Where the stubs of received capabilities wait; null: receiving one is an ApiError.");
  out.line("[[maybe_unused]] kj::WaitScope* wait_;");
  if (!interface.serves_in_fibers) declare_work_members(out, interface);
  out.close("};");
}

void emit_skeleton_definitions(CodeWriter& out, const Interface& interface) {
  const std::string name = skeleton_name(interface);
  out.line(name + "::" + name + "(std::shared_ptr<" + interface.glue_name +
           "Api> impl, kj::WaitScope* wait)");
  out.line("    : impl_(std::move(impl)), wait_(wait) {}");
  for (const Method& method : interface.all_methods) {
    out.line();
    emit_skeleton_method(out, interface, method);
  }
}

}  // namespace meshswap::plugin
