#pragma once
// Zoltan for the distributed swap (distributed_rounds.hpp): which rank swaps each block of a
// round (HSFC over the blocks' centres, weighted by their cells), and the cells' moves to
// those ranks (Zoltan_Migrate, a cell packed as a CellRecord).
#include <mpi.h>

#include <array>
#include <vector>

#include "parallel/tet_soup.hpp"

struct Zoltan_Struct;

namespace meshswap::mpi {

/// One Zoltan_Struct over a communicator, destroyed with it. Zoltan_Initialize is called
/// once per process, by the first.
class ZoltanHandle {
 public:
  explicit ZoltanHandle(MPI_Comm comm);
  ~ZoltanHandle();
  ZoltanHandle(const ZoltanHandle&) = delete;
  ZoltanHandle& operator=(const ZoltanHandle&) = delete;
  Zoltan_Struct* get() const { return zz_; }
  /// Zoltan_Set_Param, throwing MpiError when Zoltan refuses.
  void set(const char* name, const char* value);

 private:
  Zoltan_Struct* zz_ = nullptr;
};

/// The rank that swaps each block: the blocks with cells (weights[b] > 0) split by Zoltan's
/// HSFC into one part per rank of about equal weight, by their centres; -1 for a block
/// without cells. Where a rank has no block to show Zoltan, or Zoltan fails on any rank, the
/// blocks with cells go to the ranks in turn. Every rank passes the same arrays and gets the same answer (Zoltan sees
/// block b on rank b % ranks).
std::vector<int> block_owners(MPI_Comm comm, const std::vector<std::array<double, 3>>& centres,
                              const std::vector<double>& weights);

/// A rank for each cell of this rank's part: every rank's cells split by Zoltan's HSFC into
/// one part per rank of about equal count, by their centroids (for parts of the output that
/// are balanced and compact in space); where Zoltan fails, the cells stay. Collective.
std::vector<int> cell_owners(MPI_Comm comm, const swap::TetSoup& part);

/// Moves each cell c of this rank's part to rank destination[c] (this rank's: it stays), by
/// Zoltan_Migrate. The part becomes the cells that stayed, in their order (moved down in
/// place), then the cells received, in the order Zoltan unpacks them.
void migrate_cells(MPI_Comm comm, swap::TetSoup& part, const std::vector<int>& destination);

}  // namespace meshswap::mpi
