#include "zoltan_parts.hpp"

#include <zoltan.h>

#include <cstring>
#include <string>

#include "cell_record.hpp"
#include "mpi_comm.hpp"

namespace meshswap::mpi {

namespace {

void check_zoltan(int code, const char* call) {
  if (code == ZOLTAN_OK || code == ZOLTAN_WARN) return;
  throw MpiError(std::string(call) + " failed (Zoltan error " + std::to_string(code) + ")");
}

// The blocks this rank presents to Zoltan: b with b % ranks == rank and weight > 0.
struct BlockObjects {
  const std::vector<std::array<double, 3>>& centres;
  const std::vector<double>& weights;
  std::vector<ZOLTAN_ID_TYPE> mine;
};

int block_count(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<int>(static_cast<BlockObjects*>(data)->mine.size());
}

void block_list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int wdim, float* weights,
                int* ierr) {
  const auto& blocks = *static_cast<BlockObjects*>(data);
  for (std::size_t i = 0; i < blocks.mine.size(); ++i) {
    gids[i] = blocks.mine[i];
    lids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
    if (wdim > 0) weights[i] = static_cast<float>(blocks.weights[blocks.mine[i]]);
  }
  *ierr = ZOLTAN_OK;
}

int three_dimensions(void*, int* ierr) {
  *ierr = ZOLTAN_OK;
  return 3;
}

void block_centres(void* data, int, int, int count, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR, int, double* xyz, int* ierr) {
  const auto& blocks = *static_cast<BlockObjects*>(data);
  for (int i = 0; i < count; ++i) std::memcpy(xyz + 3 * i, blocks.centres[gids[i]].data(), 3 * sizeof(double));
  *ierr = ZOLTAN_OK;
}

// This rank's cells as Zoltan's objects: global id the soup id (two words), local id the place.
int cell_count(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<int>(static_cast<const swap::TetSoup*>(data)->cell_count());
}

void cell_list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int, float*, int* ierr) {
  const auto& part = *static_cast<const swap::TetSoup*>(data);
  for (std::size_t c = 0; c < part.cell_count(); ++c) {
    gids[2 * c] = static_cast<ZOLTAN_ID_TYPE>(part.ids[c] & 0xffffffffu);
    gids[2 * c + 1] = static_cast<ZOLTAN_ID_TYPE>(part.ids[c] >> 32);
    lids[c] = static_cast<ZOLTAN_ID_TYPE>(c);
  }
  *ierr = ZOLTAN_OK;
}

void cell_centroids(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int, double* xyz, int* ierr) {
  const auto& part = *static_cast<const swap::TetSoup*>(data);
  for (int i = 0; i < count; ++i) {
    const auto& cell = part.cells[lids[i]];
    for (int a = 0; a < 3; ++a) {
      double sum = 0;
      for (const std::uint32_t v : cell) sum += part.coords[v][static_cast<std::size_t>(a)];
      xyz[3 * i + a] = sum / 4;
    }
  }
  *ierr = ZOLTAN_OK;
}

// A cell's global id is its soup id, in two ZOLTAN_ID_TYPE words (low, high); its local id
// its place in the part.
struct CellMoves {
  swap::TetSoup& part;
  swap::TetSoup arrived;
};

void record_sizes(void*, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR, int* sizes, int* ierr) {
  for (int i = 0; i < count; ++i) sizes[i] = sizeof(CellRecord);
  *ierr = ZOLTAN_OK;
}

void pack_records(void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int*, int*, int* index,
                  char* buffer, int* ierr) {
  const auto& moves = *static_cast<CellMoves*>(data);
  for (int i = 0; i < count; ++i) {
    const CellRecord r = record_of(moves.part, lids[i]);
    std::memcpy(buffer + index[i], &r, sizeof r);
  }
  *ierr = ZOLTAN_OK;
}

void unpack_records(void* data, int, int count, ZOLTAN_ID_PTR, int*, int* index, char* buffer, int* ierr) {
  auto& moves = *static_cast<CellMoves*>(data);
  moves.arrived.reserve(moves.arrived.cell_count() + static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    CellRecord r;
    std::memcpy(&r, buffer + index[i], sizeof r);
    push_record(moves.arrived, r);
  }
  *ierr = ZOLTAN_OK;
}

}  // namespace

ZoltanHandle::ZoltanHandle(MPI_Comm comm) {
  static const bool initialized = [] {
    float version = 0;
    check_zoltan(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
    return true;
  }();
  (void)initialized;
  zz_ = Zoltan_Create(comm);
  if (!zz_) throw MpiError("Zoltan_Create failed");
  set("DEBUG_LEVEL", "0");
}

ZoltanHandle::~ZoltanHandle() { Zoltan_Destroy(&zz_); }

void ZoltanHandle::set(const char* name, const char* value) {
  check_zoltan(Zoltan_Set_Param(zz_, name, value), (std::string("Zoltan_Set_Param ") + name).c_str());
}

namespace {

// Each block with cells in its turn to the next rank: where a rank has no block to present
// (Zoltan's HSFC then fails, ZOLTAN_MEMERR) or Zoltan fails on any rank.
std::vector<int> blocks_in_turn(const std::vector<double>& weights, int ranks) {
  std::vector<int> owner(weights.size(), -1);
  int next = 0;
  for (std::size_t b = 0; b < weights.size(); ++b)
    if (weights[b] > 0) owner[b] = next++ % ranks;
  return owner;
}

// A Zoltan handle for HSFC that returns every object shown with its part.
void use_hsfc(ZoltanHandle& zz, const char* gid_entries, const char* weight_dim) {
  zz.set("LB_METHOD", "HSFC");
  zz.set("NUM_GID_ENTRIES", gid_entries);
  zz.set("NUM_LID_ENTRIES", "1");
  zz.set("OBJ_WEIGHT_DIM", weight_dim);
  zz.set("RETURN_LISTS", "PARTS");  // every object, with its part
  zz.set("KEEP_CUTS", "0");
}

// Zoltan_LB_Partition: each object this rank showed, by its local id, with its part; empty
// (and *failed set) where Zoltan fails.
std::vector<std::pair<ZOLTAN_ID_TYPE, int>> partition(ZoltanHandle& zz, bool& failed) {
  int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
  ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr, export_lids = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr, *export_parts = nullptr;
  const int code = Zoltan_LB_Partition(zz.get(), &changes, &gid_entries, &lid_entries, &imports, &import_gids,
                                       &import_lids, &import_procs, &import_parts, &exports, &export_gids,
                                       &export_lids, &export_procs, &export_parts);
  failed = code != ZOLTAN_OK && code != ZOLTAN_WARN;
  std::vector<std::pair<ZOLTAN_ID_TYPE, int>> parts;
  if (!failed)
    for (int i = 0; i < exports; ++i) parts.emplace_back(export_lids[i], export_parts[i]);
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  return parts;
}

}  // namespace

std::vector<int> block_owners(MPI_Comm comm, const std::vector<std::array<double, 3>>& centres,
                              const std::vector<double>& weights) {
  const int me = rank_of(comm), ranks = size_of(comm);
  BlockObjects blocks{centres, weights, {}};
  for (std::size_t b = static_cast<std::size_t>(me); b < weights.size(); b += static_cast<std::size_t>(ranks)) {
    if (weights[b] > 0) blocks.mine.push_back(static_cast<ZOLTAN_ID_TYPE>(b));
  }
  if (all_reduce<std::uint64_t>(blocks.mine.size(), MPI_MIN, comm) == 0) return blocks_in_turn(weights, ranks);
  ZoltanHandle zz(comm);
  use_hsfc(zz, "1", "1");
  Zoltan_Set_Num_Obj_Fn(zz.get(), block_count, &blocks);
  Zoltan_Set_Obj_List_Fn(zz.get(), block_list, &blocks);
  Zoltan_Set_Num_Geom_Fn(zz.get(), three_dimensions, &blocks);
  Zoltan_Set_Geom_Multi_Fn(zz.get(), block_centres, &blocks);
  bool failed = false;
  std::vector<std::int32_t> owner(weights.size(), -1);
  for (const auto& [lid, part] : partition(zz, failed)) owner[blocks.mine[lid]] = part;
  if (all_reduce<std::int32_t>(failed, MPI_MAX, comm)) return blocks_in_turn(weights, ranks);
  all_reduce(owner, MPI_MAX, comm);
  for (std::size_t b = 0; b < owner.size(); ++b) {  // a block Zoltan left where it was shown
    if (owner[b] < 0 && weights[b] > 0) owner[b] = static_cast<std::int32_t>(b % static_cast<std::size_t>(ranks));
  }
  return {owner.begin(), owner.end()};
}

std::vector<int> cell_owners(MPI_Comm comm, const swap::TetSoup& part) {
  if (part.cell_count() > static_cast<std::size_t>(INT32_MAX)) throw MpiError("Zoltan: too many cells on one rank");
  ZoltanHandle zz(comm);
  use_hsfc(zz, "2", "0");
  auto* data = const_cast<swap::TetSoup*>(&part);  // Zoltan's callbacks take void*; they only read
  Zoltan_Set_Num_Obj_Fn(zz.get(), cell_count, data);
  Zoltan_Set_Obj_List_Fn(zz.get(), cell_list, data);
  Zoltan_Set_Num_Geom_Fn(zz.get(), three_dimensions, data);
  Zoltan_Set_Geom_Multi_Fn(zz.get(), cell_centroids, data);
  bool failed = false;  // then every cell stays where it is
  std::vector<int> owner(part.cell_count(), rank_of(comm));
  for (const auto& [lid, rank] : partition(zz, failed)) owner[lid] = rank;
  return owner;
}

void migrate_cells(MPI_Comm comm, swap::TetSoup& part, const std::vector<int>& destination) {
  const int me = rank_of(comm);
  std::vector<ZOLTAN_ID_TYPE> gids, lids;
  std::vector<int> procs;
  for (std::size_t c = 0; c < part.cell_count(); ++c) {
    if (destination[c] == me) continue;
    gids.push_back(static_cast<ZOLTAN_ID_TYPE>(part.ids[c] & 0xffffffffu));
    gids.push_back(static_cast<ZOLTAN_ID_TYPE>(part.ids[c] >> 32));
    lids.push_back(static_cast<ZOLTAN_ID_TYPE>(c));
    procs.push_back(destination[c]);
  }
  if (procs.size() > static_cast<std::size_t>(INT32_MAX)) throw MpiError("Zoltan_Migrate: too many cells to move at once");
  CellMoves moves{part, {}};
  ZoltanHandle zz(comm);
  zz.set("NUM_GID_ENTRIES", "2");
  zz.set("NUM_LID_ENTRIES", "1");
  Zoltan_Set_Obj_Size_Multi_Fn(zz.get(), record_sizes, &moves);
  Zoltan_Set_Pack_Obj_Multi_Fn(zz.get(), pack_records, &moves);
  Zoltan_Set_Unpack_Obj_Multi_Fn(zz.get(), unpack_records, &moves);
  std::vector<int> parts = procs;
  check_zoltan(Zoltan_Migrate(zz.get(), -1, nullptr, nullptr, nullptr, nullptr, static_cast<int>(procs.size()),
                              gids.data(), lids.data(), procs.data(), parts.data()),
               "Zoltan_Migrate (the cells to their blocks' ranks)");
  // The part: the cells that stayed, moved down in place, in their order; then the arrivals.
  std::size_t kept = 0;
  for (std::size_t c = 0; c < part.cell_count(); ++c) {
    if (destination[c] != me) continue;
    if (kept != c) {
      part.cells[kept] = part.cells[c];
      part.regions[kept] = part.regions[c];
      part.face_models[kept] = part.face_models[c];
      part.ids[kept] = part.ids[c];
    }
    ++kept;
  }
  part.cells.resize(kept);
  part.regions.resize(kept);
  part.face_models.resize(kept);
  part.ids.resize(kept);
  part.reserve(kept + moves.arrived.cell_count());
  for (std::size_t c = 0; c < moves.arrived.cell_count(); ++c) push_record(part, record_of(moves.arrived, c));
}

}  // namespace meshswap::mpi
