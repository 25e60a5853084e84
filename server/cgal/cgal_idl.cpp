// The three interfaces of one mesh on CGAL: Mesh (cgal_mesh_api.hpp), Model (the model the
// mesh was read with, served as meshswap's database serves its own: api::GeomModelApi) and
// Relations.
#include "cgal_idl.hpp"

#include <stdexcept>

#include "api/db_model.hpp"
#include "cgal_entities_2.hpp"
#include "cgal_entities_3.hpp"
#include "cgal_mesh_api.hpp"
#include "db/error.hpp"

namespace meshswap::cgal {

namespace {

using db::DbError;
using db::ErrorCode;

/// Classification as CGAL holds it (a cell's subdomain or face region, a facet's surface
/// patch or model edge, else its cells' region; a vertex's model entity as read). It changes
/// only with the cavity calls, which set it for what they make.
template <typename Entities>
class CgalRelations final : public idl::glue::RelationsApi {
 public:
  explicit CgalRelations(std::shared_ptr<CgalInstance<Entities>> instance) : instance_(std::move(instance)) {}

  Id getEntClassification(Id entity) override {
    return instance_->loaded("getEntClassification").classification(entity, "getEntClassification");
  }
  void getEntArrClassification(std::span<const Id> entities, std::vector<Id>& modelEntities) override {
    Entities& m = instance_->loaded("getEntArrClassification");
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
  std::shared_ptr<CgalInstance<Entities>> instance_;
};

template <typename Entities>
std::shared_ptr<CgalInstance<Entities>> interfaces_on(CgalIdl& out) {
  auto instance = std::make_shared<CgalInstance<Entities>>();
  out.mesh = std::make_shared<CgalMeshApi<Entities>>(instance);
  out.model = std::make_shared<api::GeomModelApi>([instance]() -> const db::GeomModel& {
    static const db::GeomModel none;
    return instance->entities ? instance->entities->model() : none;
  });
  out.relations = std::make_shared<CgalRelations<Entities>>(instance);
  return instance;
}

}  // namespace

CgalIdl new_cgal_idl(int dim) {
  CgalIdl out;
  if (dim == 2) out.instance_2d = interfaces_on<CgalEntities2>(out);
  else out.instance_3d = interfaces_on<CgalEntities3>(out);
  return out;
}

CgalIdl new_cgal_idl(const io::MeshData& data) {
  CgalIdl out = new_cgal_idl(data.dim);
  if (data.dim == 2) out.instance_2d->entities = std::make_unique<CgalEntities2>(data);
  else out.instance_3d->entities = std::make_unique<CgalEntities3>(data);
  return out;
}

namespace {

template <typename F>
auto on_mesh(const CgalIdl& idl, F&& f) {
  if (idl.instance_2d && idl.instance_2d->entities) return f(idl.instance_2d->entities->mesh());
  if (idl.instance_3d && idl.instance_3d->entities) return f(idl.instance_3d->entities->mesh());
  throw std::logic_error("CGAL interfaces: no mesh loaded");
}

}  // namespace

std::string validity_fault(const CgalIdl& idl) {
  return on_mesh(idl, [](const auto& mesh) { return validity_fault(mesh); });
}

io::MeshData to_mesh_data(const CgalIdl& idl) {
  return on_mesh(idl, [](const auto& mesh) { return to_mesh_data(mesh); });
}

}  // namespace meshswap::cgal
