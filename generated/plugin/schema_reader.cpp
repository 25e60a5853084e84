#include "schema_reader.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "naming.hpp"
#include "plugin_error.hpp"
#include "type_mapping.hpp"

namespace meshswap::plugin {
namespace {

constexpr std::uint64_t kCxxNameAnnotation = 0xf264a779fef191ceull;

/// Member names of the generated Stub (client) and Counting (stats, reset) classes.
constexpr std::string_view kReservedMethodNames[] = {"client", "stats", "reset"};

template <class Proto>
bool renamed_for_cxx(Proto proto) {
  for (auto annotation : proto.getAnnotations()) {
    if (annotation.getId() == kCxxNameAnnotation) return true;
  }
  return false;
}

/// "file.capnp:Outer.X" -> {"file.capnp", "Outer.X"}.
std::pair<std::string, std::string> split_display_name(const capnp::Schema& node) {
  const std::string display = node.getProto().getDisplayName().cStr();
  const std::size_t colon = display.find(':');
  return {display.substr(0, colon), display.substr(colon + 1)};
}

template <class List>
auto in_code_order(List list) {
  std::vector<decltype(list[0])> items;
  for (auto item : list) items.push_back(item);
  std::stable_sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
    return a.getProto().getCodeOrder() < b.getProto().getCodeOrder();
  });
  return items;
}

class FileReader {
 public:
  FileReader(const capnp::SchemaLoader& loader, const SourceDocs& docs,
             capnp::schema::CodeGeneratorRequest::RequestedFile::Reader file)
      : loader_(loader), docs_(docs), request_(file), file_(loader.get(file.getId())) {}

  FileModel read();

 private:
  void collect_interfaces(const capnp::Schema& scope, std::vector<capnp::InterfaceSchema>& out);
  Interface read_interface(const capnp::InterfaceSchema& schema);
  void collect_all_methods(const capnp::InterfaceSchema& schema, std::set<std::uint64_t>& seen,
                           std::vector<Method>& out);
  std::vector<Method> read_own_methods(const capnp::InterfaceSchema& schema);
  Method read_method(const capnp::InterfaceSchema& schema,
                     const capnp::InterfaceSchema::Method& method);
  std::vector<Field> read_fields(const capnp::StructSchema& fields, FieldSite site);
  void check_interface(const capnp::InterfaceSchema& schema);
  std::string local(const std::string& glue_qualified_name) const;
  void note_use(const capnp::Schema& node);
  std::vector<std::string> imported_glue_headers() const;
  std::string doc_of(std::uint64_t id) const;
  std::string doc_of_member(std::uint64_t id, unsigned index) const;

  const capnp::SchemaLoader& loader_;
  const SourceDocs& docs_;
  capnp::schema::CodeGeneratorRequest::RequestedFile::Reader request_;
  capnp::Schema file_;
  std::string glue_namespace_ = glue_namespace(file_);
  std::set<std::uint64_t> used_files_;  // files other than this one whose interfaces are used
};

FileModel FileReader::read() {
  FileModel model;
  model.schema_name = request_.getFilename().cStr();
  model.glue_namespace = glue_namespace_;
  const std::string stem = schema_stem(model.schema_name);
  model.capnp_header = base_name(model.schema_name) + ".h";
  model.header_path = stem + ".glue.hpp";
  model.source_path = stem + ".glue.cpp";
  model.header_include = base_name(model.header_path);

  std::vector<capnp::InterfaceSchema> schemas;
  collect_interfaces(file_, schemas);
  // Same-file bases first: a class must be complete before another derives from it.
  std::set<std::uint64_t> placed;
  std::function<void(const capnp::InterfaceSchema&)> place = [&](const auto& schema) {
    if (!placed.insert(schema.getProto().getId()).second) return;
    for (auto base : schema.getSuperclasses()) {
      if (file_of(loader_, base).getProto().getId() == file_.getProto().getId()) place(base);
    }
    model.interfaces.push_back(read_interface(schema));
  };
  for (const auto& schema : schemas) place(schema);
  model.imported_glue_headers = imported_glue_headers();
  return model;
}

void FileReader::collect_interfaces(const capnp::Schema& scope,
                                    std::vector<capnp::InterfaceSchema>& out) {
  for (auto nested : scope.getProto().getNestedNodes()) {
    const capnp::Schema node = loader_.get(nested.getId());
    if (node.getProto().isInterface()) out.push_back(node.asInterface());
    collect_interfaces(node, out);
  }
}

void FileReader::check_interface(const capnp::InterfaceSchema& schema) {
  const auto [file, name] = split_display_name(schema);
  if (schema.getProto().getIsGeneric()) {
    throw PluginError(file + ": interface " + name + ": generic interfaces are not supported");
  }
  if (renamed_for_cxx(schema.getProto())) {
    throw PluginError(file + ": interface " + name + ": $Cxx.name is not supported");
  }
}

Interface FileReader::read_interface(const capnp::InterfaceSchema& schema) {
  check_interface(schema);
  Interface result;
  result.idl_name = schema.getShortDisplayName().cStr();
  result.glue_name = glue_name(loader_, schema);
  result.capnp_type = capnp_cxx_type(loader_, schema);
  result.doc = doc_of(schema.getProto().getId());
  for (auto base : schema.getSuperclasses()) {
    check_interface(base);
    note_use(base);
    result.bases.push_back(local(glue_qualified(loader_, base)));
  }
  result.own_methods = read_own_methods(schema);
  std::set<std::uint64_t> seen;
  collect_all_methods(schema, seen, result.all_methods);
  for (const Method& method : result.all_methods) {
    for (const Field& param : method.params) {
      if (param.type.kind == ValueKind::capability) result.serves_in_fibers = true;
    }
    if (method.streaming) result.has_streaming = true;
  }
  return result;
}

void FileReader::collect_all_methods(const capnp::InterfaceSchema& schema,
                                     std::set<std::uint64_t>& seen, std::vector<Method>& out) {
  if (!seen.insert(schema.getProto().getId()).second) return;  // a diamond's shared base
  for (auto base : schema.getSuperclasses()) collect_all_methods(base, seen, out);
  for (Method& method : read_own_methods(schema)) out.push_back(std::move(method));
}

std::vector<Method> FileReader::read_own_methods(const capnp::InterfaceSchema& schema) {
  std::vector<Method> methods;
  for (const auto& method : in_code_order(schema.getMethods())) {
    methods.push_back(read_method(schema, method));
  }
  return methods;
}

Method FileReader::read_method(const capnp::InterfaceSchema& schema,
                               const capnp::InterfaceSchema::Method& method) {
  const auto proto = method.getProto();
  const auto [file, interface_name] = split_display_name(schema);
  Method result;
  result.idl_name = proto.getName().cStr();
  const std::string where = file + ": interface " + interface_name + ", method " + result.idl_name;
  if (proto.getImplicitParameters().size() > 0) {
    throw PluginError(where + ": generic methods are not supported");
  }
  if (renamed_for_cxx(proto)) throw PluginError(where + ": $Cxx.name is not supported");
  if (is_cxx_keyword(result.idl_name)) throw PluginError(where + ": the name is a C++ keyword");
  for (std::string_view reserved : kReservedMethodNames) {
    if (result.idl_name == reserved) {
      throw PluginError(where + ": the name is taken by the generated Stub (client) or "
                                "Counting (stats, reset) classes");
    }
  }
  result.title = title_case(result.idl_name);
  result.call_name = interface_name + "." + result.idl_name;
  result.capnp_interface = capnp_cxx_type(loader_, schema);
  result.doc = doc_of_member(schema.getProto().getId(), method.getIndex());
  result.params = read_fields(method.getParamType(), {file, interface_name, result.idl_name,
                                                      "param", ""});
  result.streaming = method.isStreaming();
  // A streaming method's result type is capnp's empty StreamResult: it has no results.
  if (!result.streaming) {
    result.results = read_fields(method.getResultType(), {file, interface_name, result.idl_name,
                                                          "result", ""});
  }
  for (Field& out : result.results) {
    const auto clashes = [&](const std::string& name) {
      return std::any_of(result.params.begin(), result.params.end(),
                         [&](const Field& param) { return param.cxx_name == name; });
    };
    if (!clashes(out.cxx_name)) continue;
    out.cxx_name += "Out";
    if (clashes(out.cxx_name)) {
      throw PluginError(where + ": result '" + out.idl_name + "' and params '" + out.idl_name +
                        "' and '" + out.cxx_name + "' need distinct C++ names");
    }
  }
  return result;
}

std::vector<Field> FileReader::read_fields(const capnp::StructSchema& fields, FieldSite site) {
  if (fields.getProto().getStruct().getDiscriminantCount() > 0) {
    throw PluginError(site.file + ": interface " + site.interface_name + ", method " +
                      site.method + ", " + site.role + "s: unions are not supported");
  }
  std::vector<Field> result;
  for (const auto& field : in_code_order(fields.getFields())) {
    const auto proto = field.getProto();
    site.field = proto.getName().cStr();
    if (proto.isGroup()) throw PluginError(describe(site) + ": groups are not supported");
    if (renamed_for_cxx(proto)) throw PluginError(describe(site) + ": $Cxx.name is not supported");
    Field mapped{site.field, cxx_identifier(site.field), title_case(site.field),
                 map_type(loader_, field.getType(), site)};
    if (mapped.type.kind == ValueKind::capability) {
      note_use(field.getType().asInterface());
      mapped.type.glue_type = local(mapped.type.glue_type);
    }
    result.push_back(std::move(mapped));
  }
  return result;
}

std::string FileReader::local(const std::string& glue_qualified_name) const {
  const std::string own = "::" + glue_namespace_ + "::";
  if (glue_qualified_name.starts_with(own)) return glue_qualified_name.substr(own.size());
  return glue_qualified_name;
}

void FileReader::note_use(const capnp::Schema& node) {
  const std::uint64_t file = file_of(loader_, node).getProto().getId();
  if (file != file_.getProto().getId()) used_files_.insert(file);
}

std::vector<std::string> FileReader::imported_glue_headers() const {
  std::vector<std::string> headers;
  for (auto import : request_.getImports()) {
    if (used_files_.count(import.getId()) == 0) continue;
    std::string name = schema_stem(import.getName().cStr()) + ".glue.hpp";
    if (name.starts_with("/")) name.erase(0, 1);
    headers.push_back(std::move(name));
  }
  return headers;
}

std::string FileReader::doc_of(std::uint64_t id) const {
  const auto found = docs_.find(id);
  return found == docs_.end() ? "" : found->second.doc;
}

std::string FileReader::doc_of_member(std::uint64_t id, unsigned index) const {
  const auto found = docs_.find(id);
  if (found == docs_.end() || index >= found->second.members.size()) return "";
  return found->second.members[index];
}

}  // namespace

SourceDocs read_source_docs(capnp::schema::CodeGeneratorRequest::Reader request) {
  SourceDocs docs;
  for (auto info : request.getSourceInfo()) {
    NodeDocs& node = docs[info.getId()];
    node.doc = info.getDocComment().cStr();
    for (auto member : info.getMembers()) node.members.emplace_back(member.getDocComment().cStr());
  }
  return docs;
}

FileModel read_file_model(const capnp::SchemaLoader& loader, const SourceDocs& docs,
                          capnp::schema::CodeGeneratorRequest::RequestedFile::Reader file) {
  return FileReader(loader, docs, file).read();
}

}  // namespace meshswap::plugin
