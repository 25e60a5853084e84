#include "linkage.hpp"

#include <kj/async.h>

#include <cassert>

#include "api/db_mesh.hpp"
#include "api/db_model.hpp"
#include "geom.glue.hpp"
#include "mesh.glue.hpp"
#include "rel.glue.hpp"

namespace meshswap::cli {

std::optional<Linkage> parse_linkage(std::string_view name) {
  for (Linkage l : {Linkage::native, Linkage::bypass, Linkage::glue, Linkage::remote}) {
    if (name == linkage_name(l)) return l;
  }
  return std::nullopt;
}

const char* linkage_name(Linkage linkage) {
  switch (linkage) {
    case Linkage::native: return "native";
    case Linkage::bypass: return "bypass";
    case Linkage::glue: return "glue";
    case Linkage::remote: return "remote";
  }
  return "?";
}

std::optional<views::CallPattern> parse_call_pattern(std::string_view name) {
  if (name == "single") return views::CallPattern::single;
  if (name == "block") return views::CallPattern::block;
  return std::nullopt;
}

const char* call_pattern_name(views::CallPattern pattern) {
  return pattern == views::CallPattern::single ? "single" : "block";
}

namespace {

SwapRun run_glue(const MeshInterfaces& on, const ApiCalls& how, const SwapPlan& plan, const ProgressReport& progress) {
  using namespace idl::glue;
  kj::EventLoop loop;
  kj::WaitScope wait(loop);
  idl::Mesh::Client mesh_client = kj::heap<MeshSkeleton>(on.mesh, &wait);
  idl::Model::Client model_client = kj::heap<ModelSkeleton>(on.model, &wait);
  idl::Relations::Client rel_client = kj::heap<RelationsSkeleton>(on.relations, &wait);
  MeshStub mesh_stub(mesh_client, wait);
  ModelStub model_stub(model_client, wait);
  RelationsStub rel_stub(rel_client, wait);
  return run_swaps(views::ApiMesh{mesh_stub, model_stub, rel_stub}, how, plan, progress);
}

}  // namespace

SwapRun run_through(const MeshInterfaces& on, Linkage linkage, const ApiCalls& how, const SwapPlan& plan,
                    const ProgressReport& progress) {
  assert(linkage == Linkage::bypass || linkage == Linkage::glue);
  if (linkage == Linkage::glue) return run_glue(on, how, plan, progress);
  return run_swaps(views::ApiMesh{*on.mesh, *on.model, *on.relations}, how, plan, progress);
}

SwapRun run_in_process(const std::shared_ptr<api::MeshInstance>& mesh, Linkage linkage, const ApiCalls& how,
                       const SwapPlan& plan, const ProgressReport& progress) {
  switch (linkage) {
    case Linkage::native: return run_swaps(mesh->db(), plan, progress);
    case Linkage::bypass:
    case Linkage::glue:
      return run_through({std::make_shared<api::DbMesh>(mesh), std::make_shared<api::DbModel>(mesh),
                          std::make_shared<api::DbRelations>(mesh)},
                         linkage, how, plan, progress);
    case Linkage::remote: break;
  }
  assert(false && "remote runs through run_remote");
  return {};
}

}  // namespace meshswap::cli
