#pragma once
// ServerSwap2D / ServerSwap3D: the Swap2D and Swap3D interfaces (idl/swap.capnp) run by a
// server on a mesh it holds, with the kernels on the database's own view. A mesh from
// elsewhere is refused (a server method may not wait on another process).
#include <memory>
#include <optional>

#include "api/db_mesh.hpp"
#include "swap2d/decide.hpp"
#include "swap.glue.hpp"

namespace meshswap::service {

using idl::SwapType;

/// What Swap2D and Swap3D share: the criterion, recursion and the mesh.
template <typename Interface>
class SwapSettings : public Interface {
 public:
  void setSwapType(SwapType type) override;
  void setUserQualMeasure(std::shared_ptr<idl::glue::QualMeasureApi> measure) override;
  SwapType getSwapType() override { return type_; }
  void setSwapRecursion(bool allowed) override { recursion_ = allowed; }
  bool isRecursionAllowed() override { return recursion_; }
  void setMeshData(std::shared_ptr<idl::glue::MeshApi> mesh) override;
  void setModelData(std::shared_ptr<idl::glue::ModelApi> model) override { model_ = std::move(model); }
  void setAssocData(std::shared_ptr<idl::glue::RelationsApi> relations) override { relations_ = std::move(relations); }

 protected:
  db::MeshDb& mesh(const char* call, int dim);
  swap::CriterionChoice choice() const;

  SwapType type_ = SwapType::DELAUNAY;
  bool recursion_ = true;
  std::shared_ptr<swap::QualMeasure> user_;
  std::shared_ptr<idl::glue::MeshApi> mesh_;
  std::shared_ptr<idl::glue::ModelApi> model_;
  std::shared_ptr<idl::glue::RelationsApi> relations_;
};

class ServerSwap2D final : public SwapSettings<idl::glue::Swap2DApi> {
 public:
  std::int32_t swap(std::uint64_t entity) override;
  std::int32_t swapAll(std::uint64_t set, std::uint64_t tag) override;
};

class ServerSwap3D final : public SwapSettings<idl::glue::Swap3DApi> {
 public:
  std::int32_t swap(std::uint64_t entity) override;
  std::int32_t swapAll(std::uint64_t set, std::uint64_t tag) override;
  void setEdgeSwapping(bool allowed) override { edge_swapping_ = allowed; }
  bool isEdgeSwappingAllowed() override { return edge_swapping_; }
  void setBdryMutable(bool allowed) override { boundary_mutable_ = allowed; }
  bool isBdryMutable() override { return boundary_mutable_; }

 private:
  bool edge_swapping_ = true;
  bool boundary_mutable_ = false;
};

}  // namespace meshswap::service
