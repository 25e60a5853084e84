// The three interfaces of one mesh on CGAL: Mesh (cgal_mesh_api_3.hpp), Model (the model
// the mesh was read with, as meshswap's database serves it: api::GeomModelApi) and Relations.
#include "cgal_idl_3.hpp"

#include <stdexcept>

#include "api/db_model.hpp"
#include "cgal_mesh_api_3.hpp"
#include "db/error.hpp"

namespace meshswap::cgal {

namespace {

using db::DbError;
using db::ErrorCode;
using Id = std::uint64_t;

/// Classification as the complex holds it: a cell's subdomain, a facet's surface patch (or
/// its cells' subdomain), a vertex's model entity as read. It changes only with the cavity
/// calls, which set it for what they make.
class CgalRelations3 final : public idl::glue::RelationsApi {
 public:
  explicit CgalRelations3(std::shared_ptr<CgalInstance3> instance) : instance_(std::move(instance)) {}

  Id getEntClassification(Id entity) override {
    return instance_->loaded("getEntClassification").classification(entity, "getEntClassification");
  }
  void getEntArrClassification(std::span<const Id> entities, std::vector<Id>& modelEntities) override {
    CgalEntities3& m = instance_->loaded("getEntArrClassification");
    modelEntities.clear();
    for (const Id e : entities) modelEntities.push_back(m.classification(e, "getEntArrClassification"));
  }
  void setEntClassification(Id, Id) override { fixed("setEntClassification"); }
  void setEntArrClassification(std::span<const Id>, std::span<const Id>) override { fixed("setEntArrClassification"); }
  void rmvEntClassification(Id) override { fixed("rmvEntClassification"); }

 private:
  [[noreturn]] static void fixed(const char* call) {
    throw DbError(ErrorCode::not_supported, call,
                  "the CGAL database's classification changes only with the cavity calls (replaceCavities)");
  }
  std::shared_ptr<CgalInstance3> instance_;
};

const db::GeomModel& model_of(const CgalInstance3& instance) {
  static const db::GeomModel none;
  return instance.entities ? instance.entities->model() : none;
}

}  // namespace

CgalIdl3 new_cgal_idl_3() {
  auto instance = std::make_shared<CgalInstance3>();
  return {std::make_shared<CgalMeshApi3>(instance),
          std::make_shared<api::GeomModelApi>([instance]() -> const db::GeomModel& { return model_of(*instance); }),
          std::make_shared<CgalRelations3>(instance), instance};
}

CgalIdl3 new_cgal_idl_3(const io::MeshData& data) {
  CgalIdl3 out = new_cgal_idl_3();
  out.instance->entities = std::make_unique<CgalEntities3>(data);
  return out;
}

const CgalMesh3& cgal_mesh_of(const CgalIdl3& idl) {
  if (!idl.instance || !idl.instance->entities) throw std::logic_error("cgal_mesh_of: no mesh loaded");
  return idl.instance->entities->mesh();
}

}  // namespace meshswap::cgal
