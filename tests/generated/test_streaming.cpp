// Streaming methods (`-> stream`) through the glue, on both linkages: the stub sends without
// waiting, the calls arrive in order before a later ordinary call, and a failure is raised by
// the stub's next call, with the failed call's code and reason.
#include <gtest/gtest.h>

#include "probe_connection.hpp"
#include "probe_impls.hpp"

namespace meshswap::probe::testing {
namespace {

class Streaming : public ::testing::TestWithParam<Linkage> {
 protected:
  // Locally, a capability the glue gets back from this process's own skeleton arrives as its
  // Api, with no stub between: so the local stub is built by hand, over a local capability.
  std::shared_ptr<CounterApi> open_counter() {
    if (GetParam() == Linkage::two_party) return connection.stub().openCounter(100);
    local = std::make_shared<CounterImpl>(100);
    Counter::Client client = kj::heap<glue::CounterSkeleton>(local);
    return std::make_shared<glue::CounterStub>(client, connection.wait());
  }
  const CounterImpl& served() const { return local ? *local : *impl->counters.at(0); }

  std::shared_ptr<ProbeImpl> impl = std::make_shared<ProbeImpl>();
  ProbeConnection connection{GetParam(), impl};
  std::shared_ptr<CounterImpl> local;
  std::shared_ptr<CounterApi> counter = open_counter();
};

TEST_P(Streaming, PushesArriveInOrderBeforeTheNextCall) {
  counter->push(1);
  counter->push(2);
  counter->push(3);
  EXPECT_EQ(counter->add(0), 106);
  EXPECT_EQ(served().total(), 106);
}

TEST_P(Streaming, ManyPushesInARowPassTheFlowControlWindow) {
  std::int64_t sum = 100;
  for (std::int64_t i = 1; i <= 5000; ++i) {
    counter->push(i);
    sum += i;
  }
  EXPECT_EQ(counter->add(0), sum);
}

TEST_P(Streaming, AFailedPushIsRaisedByTheNextCall) {
  counter->push(5);
  counter->push(-1);
  try {
    counter->add(1);
    FAIL() << "the push's failure was not raised";
  } catch (const ApiError& error) {
    EXPECT_EQ(error.code(), static_cast<int>(ErrorCode::invalid_argument));
    EXPECT_NE(std::string(error.what()).find("negative amount -1"), std::string::npos) << error.what();
  }
  EXPECT_EQ(served().total(), 105);  // the push before it happened, the add did not
  EXPECT_THROW(counter->add(0), ApiError);      // and the counter stays failed
}

INSTANTIATE_TEST_SUITE_P(Linkages, Streaming, ::testing::Values(Linkage::local, Linkage::two_party),
                         [](const auto& test) { return linkage_name(test.param); });

}  // namespace
}  // namespace meshswap::probe::testing
