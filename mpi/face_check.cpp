#include "face_check.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "collective_step.hpp"
#include "cell_faces.hpp"
#include "io/mesh_file_error.hpp"
#include "mpi_comm.hpp"

namespace meshswap::mpi {
namespace {

using Key = FaceKey;

struct FaceRecord {
  Key key;               // rising
  std::int32_t region;   // the cell's
  std::uint64_t cell;    // its id
  std::uint32_t side;    // 0 or 1: the parity of the cell's outward face against the key
  std::uint32_t unused = 0;
};

std::size_t rank_of_key(const Key& k, std::size_t ranks) { return FaceKeyHash{}(k) % ranks; }

// The rising key of a face and the parity of the permutation that sorts it.
std::pair<Key, std::uint32_t> key_and_side(Key face) {
  std::uint32_t swaps = 0;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i + 1 < 3; ++i)
      if (face[i] > face[i + 1]) std::swap(face[i], face[i + 1]), ++swaps;
  return {face, swaps % 2};
}

std::string text_of(const Key& k) {
  return "(" + std::to_string(k[0]) + " " + std::to_string(k[1]) + " " + std::to_string(k[2]) + ")";
}

void check_run(const FaceRecord* first, std::size_t n, bool listed, const std::filesystem::path& label);

// A face of one of this rank's cells, for matching here first: 16 bytes.
struct LocalFace {
  Key key;
  std::uint32_t cell_and_side;  // cell << 1 | side
};

std::vector<LocalFace> local_faces(const swap::TetSoup& part) {
  if (part.cell_count() >= (std::size_t{1} << 31)) throw std::length_error("check_faces: too many cells on one rank");
  std::vector<LocalFace> faces;
  faces.reserve(4 * part.cell_count());
  for (std::size_t c = 0; c < part.cell_count(); ++c)
    for (int i = 0; i < 4; ++i) {
      const auto [key, side] = key_and_side(outward_face(part.cells[c], i));
      faces.push_back({key, static_cast<std::uint32_t>(c << 1) | side});
    }
  std::sort(faces.begin(), faces.end(), [](const LocalFace& a, const LocalFace& b) {
    return std::tie(a.key, a.cell_and_side) < std::tie(b.key, b.cell_and_side);
  });
  return faces;
}

// The faces this rank cannot settle alone, for the ranks their keys hash to: those on one of
// its cells (a boundary, or a seam between ranks: the other side may be elsewhere), and
// those on two of its cells that are listed (the owner must see every cell of a listed facet).
// A face on two of its cells and not listed is settled here (a third cell elsewhere would be
// sent as a face on one cell, unlisted: an error there).
std::vector<std::vector<FaceRecord>> faces_by_rank(const swap::TetSoup& part, const std::vector<Key>& all_listed,
                                                   std::size_t ranks, const std::filesystem::path& label) {
  const std::vector<LocalFace> faces = local_faces(part);
  std::vector<std::vector<FaceRecord>> out(ranks);
  std::vector<FaceRecord> run;
  for (std::size_t first = 0; first < faces.size();) {
    std::size_t last = first + 1;
    while (last < faces.size() && faces[last].key == faces[first].key) ++last;
    run.clear();
    for (std::size_t k = first; k < last; ++k) {
      const std::uint32_t c = faces[k].cell_and_side >> 1;
      run.push_back({faces[k].key, part.regions[c], part.ids[c], faces[k].cell_and_side & 1u});
    }
    const bool listed = std::binary_search(all_listed.begin(), all_listed.end(), faces[first].key);
    if (run.size() == 1 || listed) {
      for (const FaceRecord& r : run) out[rank_of_key(r.key, ranks)].push_back(r);
    } else {
      check_run(run.data(), run.size(), listed, label);
    }
    first = last;
  }
  return out;
}

std::vector<Key> listed_keys(const std::vector<std::uint32_t>& listed) {
  std::vector<Key> keys;
  keys.reserve(listed.size() / 3);
  for (std::size_t k = 0; k + 2 < listed.size(); k += 3) keys.push_back(key_and_side({listed[k], listed[k + 1], listed[k + 2]}).first);
  std::sort(keys.begin(), keys.end());
  return keys;
}

// The listed facets whose keys hash to this rank, rising.
std::vector<Key> listed_here(const std::vector<std::uint32_t>& listed, std::size_t rank, std::size_t ranks,
                             const std::filesystem::path& label) {
  std::vector<Key> keys;
  for (std::size_t k = 0; k + 2 < listed.size(); k += 3) {
    const Key key = key_and_side({listed[k], listed[k + 1], listed[k + 2]}).first;
    if (rank_of_key(key, ranks) == rank) keys.push_back(key);
  }
  std::sort(keys.begin(), keys.end());
  if (const auto twice = std::adjacent_find(keys.begin(), keys.end()); twice != keys.end())
    throw io::MeshFileError(label, "facet " + text_of(*twice) + " is listed twice");
  return keys;
}

void check_run(const FaceRecord* first, std::size_t n, bool listed, const std::filesystem::path& label) {
  const std::string face = "facet " + text_of(first->key);
  if (n > 2) {
    std::string cells;
    for (std::size_t i = 0; i < n; ++i) cells += (i ? ", " : "") + std::to_string(first[i].cell);
    throw io::MeshFileError(label, face + " is on " + std::to_string(n) + " cells (" + cells +
                                       "); at most two cells may share a facet");
  }
  if (n == 2 && first[0].side == first[1].side)
    throw io::MeshFileError(label, "cells " + std::to_string(first[0].cell) + " and " + std::to_string(first[1].cell) +
                                       " lie on the same side of " + face + " (duplicate or overlapping cells)");
  const bool boundary = n == 1, interface = n == 2 && first[0].region != first[1].region;
  if ((boundary || interface) && !listed)
    throw io::MeshFileError(label, std::string(boundary ? "boundary " : "interface ") + face + " of cell " +
                                       std::to_string(first[0].cell) +
                                       " is not listed: a mesh with facets must list (classify) every boundary and "
                                       "interface facet (gmsh: save all elements, Mesh.SaveAll = 1)");
}

void check_received(std::vector<FaceRecord>& faces, const std::vector<Key>& listed, const std::filesystem::path& label) {
  std::sort(faces.begin(), faces.end(), [](const FaceRecord& a, const FaceRecord& b) {
    return std::tie(a.key, a.cell, a.side) < std::tie(b.key, b.cell, b.side);
  });
  auto next_listed = listed.begin();
  for (std::size_t first = 0; first < faces.size();) {
    std::size_t last = first + 1;
    while (last < faces.size() && faces[last].key == faces[first].key) ++last;
    while (next_listed != listed.end() && *next_listed < faces[first].key)
      throw io::MeshFileError(label, "facet " + text_of(*next_listed) + " is listed but is not a face of any cell");
    const bool is_listed = next_listed != listed.end() && *next_listed == faces[first].key;
    if (is_listed) ++next_listed;
    check_run(&faces[first], last - first, is_listed, label);
    first = last;
  }
  if (next_listed != listed.end())
    throw io::MeshFileError(label, "facet " + text_of(*next_listed) + " is listed but is not a face of any cell");
}

}  // namespace

int check_faces(MPI_Comm comm, const std::filesystem::path& label, const swap::TetSoup& part,
                const std::vector<std::uint32_t>& listed) {
  const auto ranks = static_cast<std::size_t>(size_of(comm));
  const auto rank = static_cast<std::size_t>(rank_of(comm));
  const std::vector<Key> all_listed = listed_keys(listed);
  std::vector<std::vector<FaceRecord>> outgoing;
  if (int code = collectively(comm, "meshswap-mpi", [&] { outgoing = faces_by_rank(part, all_listed, ranks, label); })) return code;
  std::vector<FaceRecord> faces = mpi::exchange(outgoing, comm);
  outgoing = {};
  return collectively(comm, "meshswap-mpi", [&] { check_received(faces, listed_here(listed, rank, ranks, label), label); });
}

}  // namespace meshswap::mpi
