#include "naming.hpp"

#include <algorithm>
#include <iterator>
#include <vector>

namespace meshswap::plugin {
namespace {

constexpr std::uint64_t kCxxNamespaceAnnotation = 0xb9c6f99ebf805f2cull;

constexpr std::string_view kCxxKeywords[] = {
    "alignas",   "alignof",      "and",          "and_eq",      "asm",          "auto",
    "bitand",    "bitor",        "bool",         "break",       "case",         "catch",
    "char",      "char8_t",      "char16_t",     "char32_t",    "class",        "compl",
    "concept",   "const",        "consteval",    "constexpr",   "constinit",    "const_cast",
    "continue",  "co_await",     "co_return",    "co_yield",    "decltype",     "default",
    "delete",    "do",           "double",       "dynamic_cast", "else",        "enum",
    "explicit",  "export",       "extern",       "false",       "float",        "for",
    "friend",    "goto",         "if",           "inline",      "int",          "long",
    "mutable",   "namespace",    "new",          "noexcept",    "not",          "not_eq",
    "nullptr",   "operator",     "or",           "or_eq",       "private",      "protected",
    "public",    "register",     "reinterpret_cast", "requires", "return",      "short",
    "signed",    "sizeof",       "static",       "static_assert", "static_cast", "struct",
    "switch",    "template",     "this",         "thread_local", "throw",       "true",
    "try",       "typedef",      "typeid",       "typename",    "union",        "unsigned",
    "using",     "virtual",      "void",         "volatile",    "wchar_t",      "while",
    "xor",       "xor_eq",       "final",        "override",    "import",       "module",
    "NULL",
};

/// The node and its enclosing scopes below the file, outermost first.
std::vector<capnp::Schema> scope_chain(const capnp::SchemaLoader& loader,
                                       const capnp::Schema& node) {
  std::vector<capnp::Schema> chain;
  for (capnp::Schema scope = node; !scope.getProto().isFile();
       scope = loader.get(scope.getProto().getScopeId())) {
    chain.push_back(scope);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

}  // namespace

std::string title_case(std::string_view name) {
  std::string title(name);
  if (!title.empty() && title[0] >= 'a' && title[0] <= 'z') title[0] = char(title[0] - 'a' + 'A');
  return title;
}

bool is_cxx_keyword(std::string_view name) {
  return std::find(std::begin(kCxxKeywords), std::end(kCxxKeywords), name) != std::end(kCxxKeywords);
}

std::string cxx_identifier(std::string_view name) {
  std::string identifier(name);
  if (is_cxx_keyword(name)) identifier += '_';
  return identifier;
}

std::string cxx_namespace(const capnp::Schema& file) {
  for (auto annotation : file.getProto().getAnnotations()) {
    if (annotation.getId() == kCxxNamespaceAnnotation) {
      std::string name = annotation.getValue().getText().cStr();
      while (name.starts_with("::")) name.erase(0, 2);
      return name;
    }
  }
  return "";
}

capnp::Schema file_of(const capnp::SchemaLoader& loader, const capnp::Schema& node) {
  capnp::Schema scope = node;
  while (!scope.getProto().isFile()) scope = loader.get(scope.getProto().getScopeId());
  return scope;
}

std::string capnp_cxx_type(const capnp::SchemaLoader& loader, const capnp::Schema& node) {
  std::string name;
  const std::string ns = cxx_namespace(file_of(loader, node));
  if (!ns.empty()) name = "::" + ns;
  for (const capnp::Schema& scope : scope_chain(loader, node)) {
    name += "::";
    name += scope.getShortDisplayName().cStr();
  }
  return name;
}

std::string glue_name(const capnp::SchemaLoader& loader, const capnp::Schema& node) {
  std::string name;
  for (const capnp::Schema& scope : scope_chain(loader, node)) {
    name += scope.getShortDisplayName().cStr();
  }
  return name;
}

std::string glue_namespace(const capnp::Schema& file) {
  const std::string ns = cxx_namespace(file);
  return ns.empty() ? "glue" : ns + "::glue";
}

std::string glue_qualified(const capnp::SchemaLoader& loader, const capnp::Schema& node) {
  return "::" + glue_namespace(file_of(loader, node)) + "::" + glue_name(loader, node);
}

std::string schema_stem(std::string_view schema_name) {
  constexpr std::string_view kSuffix = ".capnp";
  if (schema_name.ends_with(kSuffix)) schema_name.remove_suffix(kSuffix.size());
  return std::string(schema_name);
}

std::string base_name(std::string_view path) {
  const std::size_t slash = path.rfind('/');
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

}  // namespace meshswap::plugin
