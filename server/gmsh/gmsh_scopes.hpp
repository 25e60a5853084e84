#pragma once
// Scopes over gmsh's global state, each put back as it was on exit (internal to the plugin).
#include <gmsh.h>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace meshswap::gmsh_plugin {

/// gmsh's default (General.AbortOnError = 2 under the API) throws from inside its reader and
/// leaves its "busy" lock set, so every later open silently reads nothing. With 0 the reader
/// returns normally and the reason is in the log. Restores the old value on exit.
class NoAbortOnError {
 public:
  NoAbortOnError() {
    gmsh::option::getNumber("General.AbortOnError", old_);
    gmsh::option::setNumber("General.AbortOnError", 0);
  }
  ~NoAbortOnError() { gmsh::option::setNumber("General.AbortOnError", old_); }
  NoAbortOnError(const NoAbortOnError&) = delete;
  NoAbortOnError& operator=(const NoAbortOnError&) = delete;

 private:
  double old_ = 2;
};

/// Sets gmsh options for its lifetime and puts the old values back.
class OptionScope {
 public:
  OptionScope(std::initializer_list<std::pair<const char*, double>> values) {
    for (const auto& [name, value] : values) {
      double old = 0;
      gmsh::option::getNumber(name, old);
      saved_.emplace_back(name, old);
      gmsh::option::setNumber(name, value);
    }
  }
  ~OptionScope() {
    for (const auto& [name, value] : saved_) gmsh::option::setNumber(name, value);
  }
  OptionScope(const OptionScope&) = delete;
  OptionScope& operator=(const OptionScope&) = delete;

 private:
  std::vector<std::pair<std::string, double>> saved_;
};

/// A gmsh model of our own, current while this lives, removed afterwards.
class ModelScope {
 public:
  explicit ModelScope(const std::string& name) { gmsh::model::add(name); }
  ~ModelScope() { gmsh::model::remove(); }
  ModelScope(const ModelScope&) = delete;
  ModelScope& operator=(const ModelScope&) = delete;
};

/// gmsh's models cleared now and again on exit.
class ClearedModels {
 public:
  ClearedModels() { gmsh::clear(); }
  ~ClearedModels() { gmsh::clear(); }
  ClearedModels(const ClearedModels&) = delete;
  ClearedModels& operator=(const ClearedModels&) = delete;
};

}  // namespace meshswap::gmsh_plugin
