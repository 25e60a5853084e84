#pragma once
// MeshInterfaces: the three interfaces of one mesh (idl/: Mesh, Model, Relations), on
// whichever database implements them.
#include <memory>

#include "geom.glue.hpp"
#include "mesh.glue.hpp"
#include "rel.glue.hpp"

namespace meshswap::api {

struct MeshInterfaces {
  std::shared_ptr<idl::glue::MeshApi> mesh;
  std::shared_ptr<idl::glue::ModelApi> model;
  std::shared_ptr<idl::glue::RelationsApi> relations;
};

}  // namespace meshswap::api
