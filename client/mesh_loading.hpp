#pragma once
// Loading a mesh file into the embedded database, with every check a user's file gets.
#include <filesystem>

#include "db/mesh_db.hpp"
#include "io/mesh_io.hpp"
#include "mesh_stats.hpp"

namespace meshswap::cli {

struct MeasuredMesh {
  db::MeshDb db;
  io::ReadReport report;
  MeshStats stats;  ///< of the mesh read: compute_stats(db, statistics) would give the same
};

/// Reads, validates and loads FILE, and measures the mesh read on a second thread from its
/// arrays while the database is built from them (both only read them). A file the database
/// finds invalid after loading (which the reader's checks should have caught) is reported as
/// a MeshFileError naming it.
MeasuredMesh load_and_measure(const std::filesystem::path& file, quality::Statistics statistics);

/// One line for stderr saying what the reader changed (re-oriented cells, inferred
/// classification), or empty when it changed nothing.
std::string describe_read_report(const std::filesystem::path& file, const io::ReadReport& report);

}  // namespace meshswap::cli
