#include "type_mapping.hpp"

#include <optional>

#include "naming.hpp"
#include "plugin_error.hpp"

namespace meshswap::plugin {
namespace {

using Which = capnp::schema::Type::Which;

/// The C++ type of a number type, nullopt for anything else.
std::optional<std::string> number_type(Which which) {
  switch (which) {
    case Which::INT8: return "std::int8_t";
    case Which::INT16: return "std::int16_t";
    case Which::INT32: return "std::int32_t";
    case Which::INT64: return "std::int64_t";
    case Which::UINT8: return "std::uint8_t";
    case Which::UINT16: return "std::uint16_t";
    case Which::UINT32: return "std::uint32_t";
    case Which::UINT64: return "std::uint64_t";
    case Which::FLOAT32: return "float";
    case Which::FLOAT64: return "double";
    default: return std::nullopt;
  }
}

/// The capnp spelling of an unsupported type, for messages.
std::string type_name(capnp::Type type) {
  switch (type.which()) {
    case Which::VOID: return "Void";
    case Which::BOOL: return "Bool";
    case Which::TEXT: return "Text";
    case Which::DATA: return "Data";
    case Which::LIST: return "List(" + type_name(type.asList().getElementType()) + ")";
    case Which::ENUM: return std::string("enum ") + type.asEnum().getShortDisplayName().cStr();
    case Which::STRUCT:
      return std::string("struct ") + type.asStruct().getShortDisplayName().cStr();
    case Which::INTERFACE:
      return std::string("interface ") + type.asInterface().getShortDisplayName().cStr();
    case Which::ANY_POINTER: return "AnyPointer";
    case Which::INT8: return "Int8";
    case Which::INT16: return "Int16";
    case Which::INT32: return "Int32";
    case Which::INT64: return "Int64";
    case Which::UINT8: return "UInt8";
    case Which::UINT16: return "UInt16";
    case Which::UINT32: return "UInt32";
    case Which::UINT64: return "UInt64";
    case Which::FLOAT32: return "Float32";
    case Which::FLOAT64: return "Float64";
  }
  return "an unknown type";
}

[[noreturn]] void refuse(const FieldSite& site, const std::string& what) {
  throw PluginError(describe(site) + ": " + what +
                    " is not supported by the glue (supported: Bool, integers, floats, enums, "
                    "Text, Data, List of numbers or enums, non-generic interfaces)");
}

void require_not_generic(const capnp::Schema& schema, const FieldSite& site) {
  if (schema.getProto().getIsGeneric()) {
    refuse(site, std::string("generic ") + schema.getProto().getDisplayName().cStr());
  }
}

ValueType list_type(const capnp::SchemaLoader& loader, capnp::Type element, const FieldSite& site) {
  if (auto number = number_type(element.which())) return {ValueKind::list, *number, "", ""};
  if (element.which() == Which::ENUM) {
    require_not_generic(element.asEnum(), site);
    return {ValueKind::list, capnp_cxx_type(loader, element.asEnum()), "", ""};
  }
  refuse(site, "List(" + type_name(element) + ")");
}

}  // namespace

std::string describe(const FieldSite& site) {
  return site.file + ": interface " + site.interface_name + ", method " + site.method + ", " +
         site.role + " '" + site.field + "'";
}

ValueType map_type(const capnp::SchemaLoader& loader, capnp::Type type, const FieldSite& site) {
  if (type.isAnyPointer() &&
      (type.getBrandParameter() != nullptr || type.getImplicitParameter() != nullptr)) {
    refuse(site, "a generic parameter");
  }
  if (auto number = number_type(type.which())) return {ValueKind::scalar, *number, "", ""};
  switch (type.which()) {
    case Which::BOOL: return {ValueKind::scalar, "bool", "", ""};
    case Which::TEXT: return {ValueKind::text, "", "", ""};
    case Which::DATA: return {ValueKind::data, "", "", ""};
    case Which::ENUM:
      require_not_generic(type.asEnum(), site);
      return {ValueKind::enumeration, capnp_cxx_type(loader, type.asEnum()), "", ""};
    case Which::LIST: return list_type(loader, type.asList().getElementType(), site);
    case Which::INTERFACE:
      require_not_generic(type.asInterface(), site);
      return {ValueKind::capability, "", capnp_cxx_type(loader, type.asInterface()),
              glue_qualified(loader, type.asInterface())};
    default: refuse(site, type_name(type));
  }
}

std::string api_param_type(const ValueType& type) {
  switch (type.kind) {
    case ValueKind::scalar:
    case ValueKind::enumeration: return type.element;
    case ValueKind::text: return "std::string_view";
    case ValueKind::data: return "std::span<const std::byte>";
    case ValueKind::list: return "std::span<const " + type.element + ">";
    case ValueKind::capability: return "std::shared_ptr<" + type.glue_type + "Api>";
  }
  return "";
}

std::string held_type(const ValueType& type) {
  switch (type.kind) {
    case ValueKind::scalar:
    case ValueKind::enumeration: return type.element;
    case ValueKind::text: return "std::string";
    case ValueKind::data: return "std::vector<std::byte>";
    case ValueKind::list: return "std::vector<" + type.element + ">";
    case ValueKind::capability: return "std::shared_ptr<" + type.glue_type + "Api>";
  }
  return "";
}

std::string api_out_param_type(const ValueType& type) { return held_type(type) + "&"; }

std::string api_return_type(const ValueType& type) { return held_type(type); }

}  // namespace meshswap::plugin
