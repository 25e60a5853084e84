#include "emit.hpp"
#include "type_mapping.hpp"

namespace meshswap::plugin {

std::vector<std::string> api_parameters(const Method& method) {
  std::vector<std::string> parameters;
  for (const Field& param : method.params) {
    parameters.push_back(api_param_type(param.type) + " " + param.cxx_name);
  }
  if (!method.returns_value()) {
    for (const Field& result : method.results) {
      parameters.push_back(api_out_param_type(result.type) + " " + result.cxx_name);
    }
  }
  return parameters;
}

std::string api_return(const Method& method) {
  return method.returns_value() ? api_return_type(method.results[0].type) : "void";
}

std::string api_signature(const Method& method, const std::string& leading,
                          const std::string& scope, const std::string& tail, int indent) {
  return wrap_list(leading + api_return(method) + " " + scope + method.idl_name + "(",
                   api_parameters(method), ")" + tail, indent);
}

void emit_forwarded_call(CodeWriter& out, const Method& method) {
  const std::string call = std::string(method.returns_value() ? "return " : "") + "inner_." +
                           method.idl_name + "(";
  out.line(wrap_list(call, forwarded_arguments(method), ");", out.column()));
}

std::vector<std::string> forwarded_arguments(const Method& method) {
  std::vector<std::string> arguments;
  const auto forward = [&](const Field& field) {
    arguments.push_back(field.type.kind == ValueKind::capability
                            ? "std::move(" + field.cxx_name + ")"
                            : field.cxx_name);
  };
  for (const Field& param : method.params) forward(param);
  if (!method.returns_value()) {
    for (const Field& result : method.results) arguments.push_back(result.cxx_name);
  }
  return arguments;
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string joined;
  for (std::size_t i = 0; i < items.size(); ++i) joined += (i == 0 ? "" : separator) + items[i];
  return joined;
}

}  // namespace meshswap::plugin
