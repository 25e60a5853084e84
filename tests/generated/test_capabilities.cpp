// Capabilities through the glue, on both linkages: a callback the server calls while it
// serves, objects handed out as results, a client's object handed in and called back, and a
// capability passed back to its sender.
#include <gtest/gtest.h>

#include "probe_connection.hpp"
#include "probe_impls.hpp"

namespace meshswap::probe::testing {
namespace {

using Call = std::pair<std::uint32_t, double>;

class Capabilities : public ::testing::TestWithParam<Linkage> {
 protected:
  std::shared_ptr<ProbeImpl> impl = std::make_shared<ProbeImpl>();
  ProbeConnection connection{GetParam(), impl};
  glue::ProbeApi& api = connection.stub();
  std::shared_ptr<HubApi> hub = api.openHub();
};

TEST_P(Capabilities, TheServerCallsTheCallbackBackDuringTheCall) {
  const auto callback = std::make_shared<RecordingCallback>(/*stop_at=*/3);
  EXPECT_EQ(hub->visit(callback, 10), 4u);
  EXPECT_EQ(callback->calls, (std::vector<Call>{{0, 0.0}, {1, 0.5}, {2, 1.0}, {3, 1.5}}));
  EXPECT_EQ(hub->visit(callback, 0), 0u);
  EXPECT_EQ(callback->calls.size(), 4u);
}

TEST_P(Capabilities, ListsAndTextCrossAFiberServedCall) {
  const auto callback = std::make_shared<RecordingCallback>();
  std::vector<std::uint32_t> accepted = {99, 98, 97, 96, 95};
  std::string summary = "stale";
  hub->visitWeights(callback, std::vector<double>{0.25, -1.0, 2.5, 0.0}, accepted, summary);
  EXPECT_EQ(accepted, (std::vector<std::uint32_t>{0, 2, 3}));
  EXPECT_EQ(summary, "3 of 4");
  EXPECT_EQ(callback->calls, (std::vector<Call>{{0, 0.25}, {1, -1.0}, {2, 2.5}, {3, 0.0}}));
}

TEST_P(Capabilities, AnInterfaceResultIsALiveServerObject) {
  const std::shared_ptr<CounterApi> counter = api.openCounter(10);
  ASSERT_NE(counter, nullptr);
  EXPECT_EQ(counter->add(5), 15);
  EXPECT_EQ(counter->add(1), 16);
  ASSERT_EQ(impl->counters.size(), 1u);
  EXPECT_EQ(impl->counters[0]->total(), 16);
}

TEST_P(Capabilities, InterfaceOutParamsAreIndependentObjects) {
  std::shared_ptr<CounterApi> first;
  std::shared_ptr<CounterApi> second;
  api.openCounterPair(7, first, second);
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first->add(1), 8);
  EXPECT_EQ(second->add(2), 9);
  EXPECT_EQ(first->add(0), 8);
}

TEST_P(Capabilities, AClientObjectHandedInIsCalledBack) {
  const auto counter = std::make_shared<CounterImpl>(100);
  EXPECT_EQ(hub->addAll(counter, std::vector<std::int64_t>{1, 2, 3}), 106);
  EXPECT_EQ(counter->total(), 106);
}

TEST_P(Capabilities, ACapabilityPassedBackStillReachesItsObject) {
  const auto callback = std::make_shared<RecordingCallback>();
  const std::shared_ptr<CallbackApi> relayed = hub->relay(callback);
  ASSERT_NE(relayed, nullptr);
  EXPECT_TRUE(relayed->onItem(42, 1.0));
  EXPECT_EQ(callback->calls, (std::vector<Call>{{42, 1.0}}));
}

TEST_P(Capabilities, ACapabilityBackInTheProcessThatServesItIsItsApi) {
  // The callback goes to the hub and comes back to this process, which serves it: it
  // arrives as the callback itself, not as a stub on a skeleton on it (both linkages).
  const auto callback = std::make_shared<RecordingCallback>();
  const std::shared_ptr<CallbackApi> relayed = hub->relay(callback);
  EXPECT_EQ(relayed.get(), callback.get());
}

TEST_P(Capabilities, NoCapabilityTravelsAsNone) {
  EXPECT_EQ(hub->relay(nullptr), nullptr);
}

TEST_P(Capabilities, AnErrorInACallbackReachesTheOriginalCallerWithItsCode) {
  const auto counter = std::make_shared<CounterImpl>(0);
  try {
    hub->addAll(counter, std::vector<std::int64_t>{1, -5, 2});
    FAIL() << "a negative amount was accepted";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(ErrorCode::invalid_argument));
    // Locally the hub is reached as its implementation itself (a capability of this
    // process's own unwraps to its Api), and so is the counter; across a connection both
    // are called through stubs, each naming its call.
    EXPECT_STREQ(e.what(), GetParam() == Linkage::local ? "negative amount -5"
                                                        : "Hub.addAll: Counter.add: negative amount -5");
  }
  EXPECT_EQ(counter->total(), 1);
}

INSTANTIATE_TEST_SUITE_P(Linkages, Capabilities,
                         ::testing::Values(Linkage::local, Linkage::two_party),
                         [](const auto& test) { return linkage_name(test.param); });

/// A hub that forwards every call to another hub, through that hub's stub.
class ForwardingHub final : public HubApi {
 public:
  explicit ForwardingHub(std::shared_ptr<HubApi> next) : next_(std::move(next)) {}
  std::uint32_t visit(std::shared_ptr<CallbackApi> callback, std::uint32_t count) override {
    return next_->visit(std::move(callback), count);
  }
  void visitWeights(std::shared_ptr<CallbackApi> callback, std::span<const double> weights,
                    std::vector<std::uint32_t>& accepted, std::string& summary) override {
    next_->visitWeights(std::move(callback), weights, accepted, summary);
  }
  std::int64_t addAll(std::shared_ptr<CounterApi> counter,
                      std::span<const std::int64_t> amounts) override {
    return next_->addAll(std::move(counter), amounts);
  }
  std::shared_ptr<CallbackApi> relay(std::shared_ptr<CallbackApi> callback) override {
    return next_->relay(std::move(callback));
  }

 private:
  std::shared_ptr<HubApi> next_;
};

TEST(NestedFibers, AFiberServedCallCanCallAnotherThatCallsBack) {
  kj::EventLoop loop;
  kj::WaitScope wait(loop);
  Hub::Client last = kj::heap<glue::HubSkeleton>(std::make_shared<HubImpl>(), &wait);
  auto last_stub = std::make_shared<glue::HubStub>(last, wait);
  Hub::Client first = kj::heap<glue::HubSkeleton>(std::make_shared<ForwardingHub>(last_stub), &wait);
  glue::HubStub hub(first, wait);

  // caller -> first hub's fiber -> last hub's fiber -> the caller's callback, and back.
  const auto callback = std::make_shared<RecordingCallback>(/*stop_at=*/2);
  EXPECT_EQ(hub.visit(callback, 5), 3u);
  EXPECT_EQ(callback->calls, (std::vector<Call>{{0, 0.0}, {1, 0.5}, {2, 1.0}}));
  std::vector<std::uint32_t> accepted;
  std::string summary;
  hub.visitWeights(callback, std::vector<double>{-1.0, 3.0}, accepted, summary);
  EXPECT_EQ(accepted, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(summary, "1 of 2");
  EXPECT_EQ(last_stub->relay(nullptr), nullptr);  // top level again: the stub's own scope
}

}  // namespace
}  // namespace meshswap::probe::testing
