#pragma once
// Which capnp types the glue supports, and how the Api spells them.
//
//   capnp                      param                          out-parameter            return
//   Bool, IntN, UIntN, FloatN  bool, std::intN_t, ..., double  T&                       T
//   enum E                     the capnp C++ enum ::ns::E      E&                       E
//   Text                       std::string_view               std::string&             -
//   Data                       std::span<const std::byte>     std::vector<std::byte>&  -
//   List(T), T number or enum  std::span<const T>             std::vector<T>&          -
//   interface Y                std::shared_ptr<YApi>          std::shared_ptr<YApi>&   std::shared_ptr<YApi>
//
// Everything else (Void, structs, List(Bool), List(Text), lists of lists, AnyPointer, generic
// parameters and generic interfaces) is refused with a PluginError naming the field.
#include <string>

#include <capnp/schema-loader.h>
#include <capnp/schema.h>

#include "glue_model.hpp"

namespace meshswap::plugin {

/// Where a field is declared, for messages: "file: interface X, method m, param p".
struct FieldSite {
  std::string file;
  std::string interface_name;
  std::string method;
  std::string role;   // "param" or "result"
  std::string field;
};

std::string describe(const FieldSite& site);

ValueType map_type(const capnp::SchemaLoader& loader, capnp::Type type, const FieldSite& site);

std::string api_param_type(const ValueType& type);
std::string api_out_param_type(const ValueType& type);  // a reference type
std::string api_return_type(const ValueType& type);     // scalar, enum, capability only
std::string held_type(const ValueType& type);           // what an out-parameter refers to

}  // namespace meshswap::plugin
