// The counting decorators: every call forwarded unchanged, and counted (calls and seconds)
// under its method's name, in kXMethodNames order.
#include <gtest/gtest.h>

#include "probe_connection.hpp"
#include "probe_impls.hpp"

namespace meshswap::probe::testing {
namespace {

const meshswap::glue::CallStats& stats_of(const glue::ProbeCounting& counting, std::string_view name) {
  for (const auto& stats : counting.stats()) {
    if (stats.name == name) return stats;
  }
  throw std::logic_error("no method " + std::string(name));
}

TEST(Counting, TheStatsListEveryMethodInNameOrderBasesFirst) {
  ProbeImpl impl;
  glue::ProbeCounting counting(impl);
  ASSERT_EQ(counting.stats().size(), glue::kProbeMethodNames.size());
  for (std::size_t i = 0; i < glue::kProbeMethodNames.size(); ++i) {
    EXPECT_EQ(counting.stats()[i].name, glue::kProbeMethodNames[i]);
    EXPECT_EQ(counting.stats()[i].calls, 0u);
    EXPECT_EQ(counting.stats()[i].seconds, 0.0);
  }
  EXPECT_EQ(glue::kProbeMethodNames.front(), "name");  // inherited from Named
  EXPECT_EQ(glue::kProbeMethodNames.back(), "scale");
  EXPECT_EQ(glue::kHubMethodNames,
            (std::array<std::string_view, 4>{"visit", "visitWeights", "addAll", "relay"}));
}

TEST(Counting, CountsCallsAndTheirTimeThroughAStub) {
  auto impl = std::make_shared<ProbeImpl>();
  ProbeConnection connection(Linkage::local, impl);
  glue::ProbeCounting counting(connection.stub());
  for (int i = 0; i < 3; ++i) counting.ping();
  EXPECT_EQ(counting.sum(std::vector<double>{1.0, 2.0}), 3.0);
  std::string name;
  counting.name(name);
  EXPECT_EQ(name, "probe");

  EXPECT_EQ(impl->pings, 3);
  EXPECT_EQ(stats_of(counting, "ping").calls, 3u);
  EXPECT_GT(stats_of(counting, "ping").seconds, 0.0);
  EXPECT_EQ(stats_of(counting, "sum").calls, 1u);
  EXPECT_GT(stats_of(counting, "sum").seconds, 0.0);
  EXPECT_EQ(stats_of(counting, "name").calls, 1u);
  EXPECT_EQ(stats_of(counting, "echoLists").calls, 0u);
  EXPECT_EQ(stats_of(counting, "echoLists").seconds, 0.0);
}

TEST(Counting, ACallThatThrowsIsCountedAndTheErrorPassesUnchanged) {
  ProbeImpl impl;
  glue::ProbeCounting counting(impl);
  try {
    counting.fail(21, "bad argument");
    FAIL() << "no error";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.code(), 21);
    EXPECT_STREQ(e.what(), "bad argument");
  }
  EXPECT_EQ(stats_of(counting, "fail").calls, 1u);
}

TEST(Counting, ResetZeroesTheCountsAndKeepsTheNames) {
  ProbeImpl impl;
  glue::ProbeCounting counting(impl);
  counting.ping();
  EXPECT_TRUE(counting.toggle(false));
  counting.reset();
  for (std::size_t i = 0; i < counting.stats().size(); ++i) {
    EXPECT_EQ(counting.stats()[i].name, glue::kProbeMethodNames[i]);
    EXPECT_EQ(counting.stats()[i].calls, 0u);
    EXPECT_EQ(counting.stats()[i].seconds, 0.0);
  }
  counting.ping();
  EXPECT_EQ(stats_of(counting, "ping").calls, 1u);
  EXPECT_EQ(impl.pings, 2);
}

TEST(Counting, ForwardsOutParamsAndCapabilities) {
  ProbeImpl impl;
  glue::ProbeCounting counting(impl);
  std::shared_ptr<CounterApi> first;
  std::shared_ptr<CounterApi> second;
  counting.openCounterPair(3, first, second);
  EXPECT_EQ(first->add(1), 4);
  EXPECT_EQ(second->add(2), 5);

  glue::HubCounting hub(*impl.hub);
  const auto callback = std::make_shared<RecordingCallback>(1);
  EXPECT_EQ(hub.visit(callback, 5), 2u);
  EXPECT_EQ(callback->calls.size(), 2u);
  EXPECT_EQ(hub.relay(callback), callback);
  EXPECT_EQ(hub.stats()[0].calls, 1u);
  EXPECT_EQ(hub.stats()[3].calls, 1u);
}

}  // namespace
}  // namespace meshswap::probe::testing
