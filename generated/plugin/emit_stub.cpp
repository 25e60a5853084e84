// XStub: XApi over a capnp X::Client. Each call builds the request, sends it, waits for the
// response and converts it; every failure surfaces as ApiError or PeerGone naming the call.
// A streaming call (`-> stream`) is sent without waiting: its failure is raised by the stub's
// next call (runtime/stream_calls.hpp).
#include "emit.hpp"

namespace meshswap::plugin {
namespace {

std::string stub_name(const Interface& interface) { return interface.glue_name + "Stub"; }

/// Sets one request field from the Api parameter of the same name.
void write_param(CodeWriter& out, const Field& param) {
  const std::string& name = param.cxx_name;
  const std::string init = "request_.init" + param.accessor + "(runtime::size_of(" + name + "))";
  switch (param.type.kind) {
    case ValueKind::scalar:
    case ValueKind::enumeration: out.line("request_.set" + param.accessor + "(" + name + ");"); return;
    case ValueKind::text: out.line("runtime::write_text(" + init + ", " + name + ");"); return;
    case ValueKind::data: out.line("runtime::write_bytes(" + init + ", " + name + ");"); return;
    case ValueKind::list: out.line("runtime::write_list(" + init + ", " + name + ");"); return;
    case ValueKind::capability:
      out.open("if (" + name + ") {");
      out.line(wrap_list("request_.set" + param.accessor + "(",
                         {"runtime::capability_for<" + param.type.glue_type + "Skeleton, " +
                          param.type.glue_type + "Stub>(std::move(" + name + "), &wait_)"},
                         ");", out.column()));
      out.close();
      return;
  }
}

/// "<lead>has ? stub : nullptr", the Api view of a capability in the response.
std::string received_capability(const std::string& lead, const Field& result, int column) {
  return wrap_choice(lead + "response_.has" + result.accessor + "()",
                     "runtime::api_for<" + result.type.glue_type + "Skeleton, " +
                         result.type.glue_type + "Stub>(response_.get" + result.accessor +
                         "(), &wait_)",
                     "nullptr", column) + ";";
}

/// Stores one response field into the out-parameter of the same name.
void read_result(CodeWriter& out, const Field& result) {
  const std::string& name = result.cxx_name;
  const std::string get = "response_.get" + result.accessor + "()";
  switch (result.type.kind) {
    case ValueKind::scalar:
    case ValueKind::enumeration: out.line(name + " = " + get + ";"); return;
    case ValueKind::text: out.line("runtime::read_text(" + get + ", " + name + ");"); return;
    case ValueKind::data: out.line("runtime::read_bytes(" + get + ", " + name + ");"); return;
    case ValueKind::list: out.line("runtime::read_list(" + get + ", " + name + ");"); return;
    case ValueKind::capability: out.line(received_capability(name + " = ", result, out.column())); return;
  }
}

void return_result(CodeWriter& out, const Field& result) {
  if (result.type.kind == ValueKind::capability) {
    out.line(received_capability("return ", result, out.column()));
  } else {
    out.line("return response_.get" + result.accessor + "();");
  }
}

void emit_stub_method(CodeWriter& out, const Interface& interface, const Method& method) {
  out.open(api_signature(method, "", stub_name(interface) + "::", " {", 0));
  const bool returns = method.returns_value();
  out.open(std::string(returns ? "return " : "") + "runtime::call_remote(\"" + method.call_name +
           "\", " + (returns ? "[&]() -> " + api_return(method) + " {" : "[&] {"));
  if (interface.has_streaming) out.line("streams_.raise_failure();");
  out.line("auto request_ = client_." + method.idl_name + "Request();");
  for (const Field& param : method.params) write_param(out, param);
  if (method.streaming) {
    out.line("streams_.sent(\"" + method.call_name + "\", request_.send(), wait_);");
  } else if (method.results.empty()) {
    out.line("runtime::send_and_wait(request_, wait_);");
  } else {
    out.line("const auto response_ = runtime::send_and_wait(request_, wait_);");
  }
  if (returns) {
    return_result(out, method.results[0]);
  } else {
    for (const Field& result : method.results) read_result(out, result);
  }
  out.close("});");
  out.close();
}

}  // namespace

void emit_stub_class(CodeWriter& out, const Interface& interface) {
  const std::string name = stub_name(interface);
  const std::string client = interface.capnp_type + "::Client";
  out.line("/// " + interface.glue_name + "Api through a Cap'n Proto client: each call sends one "
           "request and waits\n/// for its response. Failures are ApiError or PeerGone, naming "
           "the call.");
  if (interface.has_streaming) {
    out.line("/// A streaming call is sent without waiting; its failure is raised by the next "
             "call of this stub.");
  }
  out.open("class " + name + " final : public " + interface.glue_name + "Api {");
  out.access("public");
  out.line(name + "(" + client + " client, kj::WaitScope& wait);");
  out.line("// noexcept like every Api's (kj declares a capability's destructor noexcept(false)).");
  out.line("~" + name + "() noexcept override = default;");
  out.line();
  out.line(client + "& client() { return client_; }");
  if (!interface.all_methods.empty()) out.line();
  for (const Method& method : interface.all_methods) {
    out.line(api_signature(method, "", "", " override;", out.column()));
  }
  out.line();
  out.access("private");
  out.line(client + " client_;");
  out.line("kj::WaitScope& wait_;");
  if (interface.has_streaming) {
    out.line("// The streaming calls sent; each call first raises a failure among them.");
    out.line("::meshswap::glue::StreamCalls streams_;");
  }
  out.close("};");
}

void emit_stub_definitions(CodeWriter& out, const Interface& interface) {
  const std::string name = stub_name(interface);
  out.line(name + "::" + name + "(" + interface.capnp_type + "::Client client, kj::WaitScope& wait)");
  out.line("    : client_(std::move(client)), wait_(wait) {}");
  for (const Method& method : interface.all_methods) {
    out.line();
    emit_stub_method(out, interface, method);
  }
}

}  // namespace meshswap::plugin
