// Errors through the glue: ApiError keeps its code and message, other exceptions arrive as
// failure, a lost connection is PeerGone, and calls that cannot work say why.
#include <gtest/gtest.h>

#include <kj/exception.h>

#include "probe_connection.hpp"
#include "probe_impls.hpp"
#include "runtime/wire_error.hpp"

namespace meshswap::probe::testing {
namespace {

using meshswap::glue::PeerGone;

class Errors : public ::testing::TestWithParam<Linkage> {
 protected:
  std::shared_ptr<ProbeImpl> impl = std::make_shared<ProbeImpl>();
  ProbeConnection connection{GetParam(), impl};
  glue::ProbeApi& api = connection.stub();
};

TEST_P(Errors, AnApiErrorKeepsItsCodeAndMessageAndNamesTheCall) {
  try {
    api.fail(static_cast<int>(ErrorCode::tag_not_found), "no tag named 'x'");
    FAIL() << "no error";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(ErrorCode::tag_not_found));
    EXPECT_STREQ(e.what(), "Probe.fail: no tag named 'x'");
  }
}

TEST_P(Errors, AnyCodeCrossesUnchanged) {
  for (int code : {0, 1, 22, 12345, -7}) {
    try {
      api.fail(code, "code " + std::to_string(code));
      FAIL() << "no error";
    } catch (const ApiError& e) {
      EXPECT_EQ(e.code(), code);
      EXPECT_EQ(std::string(e.what()), "Probe.fail: code " + std::to_string(code));
    }
  }
}

TEST_P(Errors, OtherExceptionsArriveAsFailure) {
  try {
    api.failOther("boom");
    FAIL() << "no error";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(ErrorCode::failure));
    EXPECT_STREQ(e.what(), "Probe.failOther: boom");
  }
}

TEST_P(Errors, TheConnectionServesOnAfterAnError) {
  EXPECT_THROW(api.fail(21, "bad"), ApiError);
  api.ping();
  EXPECT_EQ(impl->pings, 1);
}

INSTANTIATE_TEST_SUITE_P(Linkages, Errors, ::testing::Values(Linkage::local, Linkage::two_party),
                         [](const auto& test) { return linkage_name(test.param); });

TEST(PeerGoneTest, ClosingTheServerMakesEveryLaterCallPeerGone) {
  auto impl = std::make_shared<ProbeImpl>();
  ProbeConnection connection(Linkage::two_party, impl);
  connection.stub().ping();
  connection.close_server();
  try {
    connection.stub().ping();
    FAIL() << "a call to a closed server succeeded";
  } catch (const PeerGone& e) {
    EXPECT_EQ(std::string(e.what()).rfind("Probe.ping: ", 0), 0u) << e.what();
  }
  EXPECT_THROW(connection.stub().sum(std::vector<double>{1.0}), PeerGone);
  EXPECT_EQ(impl->pings, 1);
}

/// A counter whose connection is always gone (what a kj RPC layer reports).
class DisconnectedCounter final : public CounterApi {
 public:
  std::int64_t add(std::int64_t) override {
    kj::throwFatalException(KJ_EXCEPTION(DISCONNECTED, "the line went dead"));
  }
  void push(std::int64_t) override { kj::throwFatalException(KJ_EXCEPTION(DISCONNECTED, "the line went dead")); }
};

TEST(PeerGoneTest, AKjDisconnectFromTheServerSideIsPeerGone) {
  kj::EventLoop loop;
  kj::WaitScope wait(loop);
  Counter::Client client = kj::heap<glue::CounterSkeleton>(std::make_shared<DisconnectedCounter>());
  glue::CounterStub stub(client, wait);
  try {
    stub.add(1);
    FAIL() << "no error";
  } catch (const PeerGone& e) {
    EXPECT_NE(std::string(e.what()).find("Counter.add: peer disconnected: the line went dead"),
              std::string::npos)
        << e.what();
  }
}

TEST(PeerGoneTest, AStreamingCallThatFindsThePeerGoneIsRaisedByTheNextCall) {
  kj::EventLoop loop;
  kj::WaitScope wait(loop);
  Counter::Client client = kj::heap<glue::CounterSkeleton>(std::make_shared<DisconnectedCounter>());
  glue::CounterStub stub(client, wait);
  stub.push(1);  // sent, and served while the stub lets the loop run; nothing waits for it
  try {
    stub.add(1);
    FAIL() << "no error";
  } catch (const PeerGone& e) {
    EXPECT_NE(std::string(e.what()).find("Counter.push: peer disconnected: the line went dead"),
              std::string::npos)
        << e.what();
  }
}

TEST(WaitScopeTest, ASkeletonWithoutAWaitScopeRefusesCapabilitiesButServesTheRest) {
  kj::EventLoop loop;
  kj::WaitScope wait(loop);
  Hub::Client client = kj::heap<glue::HubSkeleton>(std::make_shared<HubImpl>());
  glue::HubStub hub(client, wait);
  try {
    hub.visit(std::make_shared<RecordingCallback>(), 1);
    FAIL() << "a capability was accepted";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(ErrorCode::not_supported));
    EXPECT_NE(std::string(e.what()).find("Hub.visit: received a capability, but the skeleton was "
                                         "built without a wait scope"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(hub.relay(nullptr), nullptr);
}

/// A counter that forwards to another through a stub, from a skeleton that serves directly.
class ForwardingCounter final : public CounterApi {
 public:
  explicit ForwardingCounter(std::shared_ptr<CounterApi> target) : target_(std::move(target)) {}
  std::int64_t add(std::int64_t amount) override { return target_->add(amount); }
  void push(std::int64_t amount) override { target_->push(amount); }

 private:
  std::shared_ptr<CounterApi> target_;
};

TEST(WaitScopeTest, ADirectlyServedCallCannotCallThroughAStubAndSaysSo) {
  kj::EventLoop loop;
  kj::WaitScope wait(loop);
  Counter::Client target = kj::heap<glue::CounterSkeleton>(std::make_shared<CounterImpl>(0));
  auto target_stub = std::make_shared<glue::CounterStub>(target, wait);
  Counter::Client forwarder = kj::heap<glue::CounterSkeleton>(
      std::make_shared<ForwardingCounter>(target_stub), &wait);
  glue::CounterStub stub(forwarder, wait);
  try {
    stub.add(1);
    FAIL() << "waited inside an event callback";
  } catch (const ApiError& e) {
    EXPECT_EQ(e.code(), static_cast<int>(ErrorCode::not_supported));
    EXPECT_NE(std::string(e.what()).find("served directly"), std::string::npos) << e.what();
  }
  EXPECT_EQ(target_stub->add(2), 2);  // at top level the same stub works
}

TEST(WireFormat, AnApiErrorIsFoundAfterWhatRpcPrependsAndNothingElseIsMistakenForOne) {
  const kj::Exception encoded = meshswap::glue::encode_api_error(7, "bad: size (3)");
  const std::string description = encoded.getDescription().cStr();
  EXPECT_EQ(description, "meshswap.ApiError(7): bad: size (3)");
  const auto decoded = meshswap::glue::decode_api_error("remote exception: " + description);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_EQ(decoded->code, 7);
  EXPECT_EQ(decoded->message, "bad: size (3)");
  EXPECT_FALSE(meshswap::glue::decode_api_error("remote exception: std::exception: boom"));
  EXPECT_FALSE(meshswap::glue::decode_api_error("meshswap.ApiError(x): no code"));
  EXPECT_FALSE(meshswap::glue::decode_api_error("meshswap.ApiError(7) no separator"));
}

}  // namespace
}  // namespace meshswap::probe::testing
