#pragma once
// Validating<View>: a native swap view that checks the whole database after every
// replacement (small meshes only: MeshDb::problems() is O(size)).
#include <utility>

#include <gtest/gtest.h>

namespace meshswap::testing {

template <typename View>
class Validating : public View {
 public:
  using View::View;

  template <typename... Args>
  auto replace_cells(Args&&... args) {
    auto out = View::replace_cells(std::forward<Args>(args)...);
    const auto problems = this->db_.problems();
    EXPECT_TRUE(problems.empty()) << problems.front();
    return out;
  }
};

}  // namespace meshswap::testing
