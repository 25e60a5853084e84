// A file's bytes (io/file_access.hpp): a large file is mapped, a small one read into memory,
// and either way the bytes are the file's; a mesh file read mapped is the mesh read from
// memory, and one cut short is refused the same way.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>

#include "io/file_access.hpp"
#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

using detail::FileBytes;
using detail::read_file_bytes;

// `size` bytes of every value, in an order no two runs of the same length repeat.
std::string varied_bytes(std::size_t size) {
  std::string s(size, '\0');
  std::uint32_t x = 12345;
  for (char& c : s) {
    x = x * 1664525u + 1013904223u;
    c = static_cast<char>(x >> 24);
  }
  return s;
}

TEST(FileBytes, ALargeFileIsMappedAndReadsAsItsBytes) {
  const test::ScratchDir dir;
  const std::string text = varied_bytes(FileBytes::kMappedFrom + 12345);
  test::write_text(dir / "large.bin", text);
  FileBytes bytes = read_file_bytes(dir / "large.bin");
  EXPECT_TRUE(bytes.mapped());
  EXPECT_TRUE(bytes.view() == text);
  const FileBytes moved = std::move(bytes);  // the mapping goes along, once
  EXPECT_TRUE(moved.mapped());
  EXPECT_TRUE(moved.view() == text);
  EXPECT_EQ(bytes.size(), 0u);  // NOLINT(bugprone-use-after-move): a moved-from FileBytes is empty
}

TEST(FileBytes, ASmallOrEmptyFileIsReadIntoMemory) {
  const test::ScratchDir dir;
  const std::string text = varied_bytes(FileBytes::kMappedFrom - 1);
  test::write_text(dir / "small.bin", text);
  FileBytes bytes = read_file_bytes(dir / "small.bin");
  EXPECT_FALSE(bytes.mapped());
  EXPECT_TRUE(bytes.view() == text);
  FileBytes other = read_file_bytes(dir / "small.bin");
  other = std::move(bytes);
  EXPECT_TRUE(other.view() == text);
  test::write_text(dir / "empty.bin", "");
  EXPECT_EQ(read_file_bytes(dir / "empty.bin").size(), 0u);
}

// A .msh file with a comment section (after $MeshFormat) large enough to be mapped: the same mesh as the file
// without it, read from memory; cut short inside its nodes, the same refusal as the small one.
TEST(FileBytes, AMappedMeshFileReadsAsTheSameFileReadFromMemory) {
  const test::ScratchDir dir;
  MeshData box = test::kuhn_box(3, 2, 2);
  infer_boundary_classification(box);
  write_mesh(box, dir / "small.msh");
  const std::string text = test::read_text(dir / "small.msh");
  std::string comments = "$Comments\n";
  while (comments.size() < FileBytes::kMappedFrom) comments += std::string(79, 'c') + "\n";
  comments += "$EndComments\n";
  // After $MeshFormat, which comes first.
  const auto with_comments = [&](const std::string& msh) {
    const std::size_t at = msh.find("$EndMeshFormat\n") + 15;
    return msh.substr(0, at) + comments + msh.substr(at);
  };
  test::write_text(dir / "large.msh", with_comments(text));
  ASSERT_TRUE(read_file_bytes(dir / "large.msh").mapped());
  test::expect_same_mesh(read_mesh(dir / "large.msh"), read_mesh(dir / "small.msh"));

  const std::string cut = text.substr(0, text.find("$EndNodes") - 20);
  test::write_text(dir / "cut.msh", cut);
  test::write_text(dir / "large-cut.msh", with_comments(cut));
  ASSERT_TRUE(read_file_bytes(dir / "large-cut.msh").mapped());
  // The same reason, but for its line numbers (the comments come first in the large one).
  const auto reason_of = [](const std::filesystem::path& file) {
    try {
      (void)read_mesh(file);
    } catch (const MeshFileError& e) {
      EXPECT_EQ(e.file(), file);
      std::string words;
      for (char c : e.reason()) {
        if (c < '0' || c > '9') words += c;
      }
      return words;
    }
    ADD_FAILURE() << "no error reading " << file;
    return std::string();
  };
  const std::string small_reason = reason_of(dir / "cut.msh");
  EXPECT_FALSE(small_reason.empty());
  EXPECT_EQ(reason_of(dir / "large-cut.msh"), small_reason);
}

}  // namespace
}  // namespace meshswap::io
