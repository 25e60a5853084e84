// The plugin's reading calls: gmsh::open under a logger, then a copy of every entity's nodes
// and elements (what io/gmsh_model.hpp's GmshModel holds).
#include <gmsh.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "gmsh_plugin.hpp"
#include "gmsh_scopes.hpp"
#include "io/text_format.hpp"

namespace meshswap::gmsh_plugin {
namespace {

using io::ModelEntity;
using io::ModelRef;
using io::PhysicalGroup;
using io::detail::GmshBlock;

std::string join_reasons(const std::vector<std::string>& reasons) {
  constexpr std::size_t kShown = 4;
  std::string out;
  for (std::size_t i = 0; i < reasons.size() && i < kShown; ++i) out += (i ? "; " : "") + reasons[i];
  if (reasons.size() > kShown) out += "; ...";
  return out;
}

/// Collects the "Error: ..." lines gmsh logs while it is alive (the logger is ours meanwhile).
class ErrorLog {
 public:
  ErrorLog() { gmsh::logger::start(); gmsh::logger::get(before_); }
  ~ErrorLog() { gmsh::logger::stop(); }
  ErrorLog(const ErrorLog&) = delete;
  ErrorLog& operator=(const ErrorLog&) = delete;

  /// The new error reasons (the first few, each once) joined by "; "; gmsh's generic "Error
  /// loading" only if there is no other reason.
  std::string errors() const {
    std::vector<std::string> log;
    gmsh::logger::get(log);
    std::vector<std::string> specific, generic;
    for (std::size_t i = before_.size(); i < log.size(); ++i) {
      if (!log[i].starts_with("Error: ")) continue;
      const std::string reason = io::detail::excerpt(std::string_view(log[i]).substr(7), 200);
      auto& into = reason.starts_with("Error loading") ? generic : specific;
      if (std::find(into.begin(), into.end(), reason) == into.end()) into.push_back(reason);
    }
    return join_reasons(specific.empty() ? generic : specific);
  }

 private:
  std::vector<std::string> before_;
};

void copy_entity(GmshModel& out, int dim, int tag) {
  const ModelRef ref{dim, tag};
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, dim, tag, false, false);
  out.node_tags.insert(out.node_tags.end(), node_tags.begin(), node_tags.end());
  out.coords.insert(out.coords.end(), coords.begin(), coords.end());
  out.node_entity.insert(out.node_entity.end(), node_tags.size(), ref);

  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, dim, tag);
  for (std::size_t k = 0; k < types.size(); ++k)
    out.blocks.push_back({types[k], ref, {element_tags[k].begin(), element_tags[k].end()},
                          {element_nodes[k].begin(), element_nodes[k].end()}});

  int parent_dim = -1, parent_tag = -1;
  gmsh::model::getParent(dim, tag, parent_dim, parent_tag);
  if (parent_dim >= 0) out.parents[ref] = ModelRef{parent_dim, parent_tag};

  ModelEntity entity{ref, "", {}};
  gmsh::model::getEntityName(dim, tag, entity.name);
  if (dim > 0) {
    gmsh::vectorpair boundary;
    gmsh::model::getBoundary({{dim, tag}}, boundary, false, false, false);
    for (const auto& [bdim, btag] : boundary) entity.boundary_tags.push_back(std::abs(btag));
  }
  out.entities.push_back(std::move(entity));
}

void copy_physicals(GmshModel& out) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [dim, tag] : groups) {
    PhysicalGroup g{dim, tag, "", {}};
    gmsh::model::getPhysicalName(dim, tag, g.name);
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, g.entity_tags);
    out.physicals.push_back(std::move(g));
  }
}

void copy_type_names(GmshModel& out) {
  for (const auto& b : out.blocks) {
    if (out.type_names.count(b.type)) continue;
    std::string name;
    int dim = 0, order = 0, nodes = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(b.type, name, dim, order, nodes, local, primary);
    out.type_names[b.type] = name;
  }
}

}  // namespace

GmshModel copy_current_model() {
  GmshModel out;
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities);
  for (const auto& [dim, tag] : entities) copy_entity(out, dim, tag);
  copy_physicals(out);
  copy_type_names(out);
  return out;
}

int nodes_per_type(int type) {
  std::string name;
  int dim = 0, order = 0, nodes = 0, primary = 0;
  std::vector<double> local;
  const NoAbortOnError no_abort;
  try {
    gmsh::model::mesh::getElementProperties(type, name, dim, order, nodes, local, primary);
  } catch (...) {
    return 0;
  }
  return dim < 0 ? 0 : nodes;
}

GmshModel open_file(const std::string& file) {
  const ClearedModels cleared;
  const NoAbortOnError no_abort;
  const ErrorLog log;
  bool threw = false;
  try {
    gmsh::open(file);
  } catch (...) {
    threw = true;
  }
  if (const auto errors = log.errors(); !errors.empty() || threw)
    throw std::runtime_error("gmsh could not read it: " + (errors.empty() ? std::string("no reason given") : errors));
  try {
    return copy_current_model();
  } catch (...) {
    const auto errors = log.errors();
    throw std::runtime_error("gmsh failed while extracting the mesh: " +
                             (errors.empty() ? std::string("no reason given") : errors));
  }
}

}  // namespace meshswap::gmsh_plugin
