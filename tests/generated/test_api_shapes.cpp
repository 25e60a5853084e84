// The generated signatures, one rule each (see generated/plugin/README.md). Compile-time
// checks: a wrong rule does not build.
#include <gtest/gtest.h>

#include <type_traits>

#include "glue_probe.glue.hpp"

namespace meshswap::probe {
namespace {

using base::Color;
using base::glue::CallbackApi;
using base::glue::NamedApi;
using glue::CounterApi;
using glue::HubApi;
using glue::ProbeApi;

// Scalars and enums by value; many results are out-parameters, renamed on a clash with a param.
static_assert(std::is_same_v<decltype(&ProbeApi::echoScalars),
                             void (ProbeApi::*)(bool, std::int8_t, std::int16_t, std::int32_t,
                                                std::int64_t, std::uint8_t, std::uint16_t,
                                                std::uint32_t, std::uint64_t, float, double, Color,
                                                bool&, std::int8_t&, std::int16_t&, std::int32_t&,
                                                std::int64_t&, std::uint8_t&, std::uint16_t&,
                                                std::uint32_t&, std::uint64_t&, float&, double&,
                                                Color&)>);
// Text and Data: views in, owning buffers out.
static_assert(std::is_same_v<decltype(&ProbeApi::echoBlobs),
                             void (ProbeApi::*)(std::string_view, std::span<const std::byte>,
                                                std::string&, std::vector<std::byte>&)>);
// Lists: spans in, vectors out.
static_assert(std::is_same_v<decltype(&ProbeApi::scale),
                             void (ProbeApi::*)(std::span<const double>, double,
                                                std::vector<double>&)>);
// A single scalar or enum result is returned.
static_assert(std::is_same_v<decltype(&ProbeApi::sum), double (ProbeApi::*)(std::span<const double>)>);
static_assert(std::is_same_v<decltype(&ProbeApi::classify), Color (ProbeApi::*)(std::int64_t)>);
// No results: void.
static_assert(std::is_same_v<decltype(&ProbeApi::ping), void (ProbeApi::*)()>);
// A single Text result is an out-parameter.
static_assert(std::is_same_v<decltype(&NamedApi::name), void (NamedApi::*)(std::string&)>);
// Interfaces: shared_ptr of their Api, in, returned, and out.
static_assert(std::is_same_v<decltype(&ProbeApi::openCounter),
                             std::shared_ptr<CounterApi> (ProbeApi::*)(std::int64_t)>);
static_assert(std::is_same_v<decltype(&ProbeApi::openCounterPair),
                             void (ProbeApi::*)(std::int64_t, std::shared_ptr<CounterApi>&,
                                                std::shared_ptr<CounterApi>&)>);
static_assert(std::is_same_v<decltype(&HubApi::visit),
                             std::uint32_t (HubApi::*)(std::shared_ptr<CallbackApi>, std::uint32_t)>);
static_assert(std::is_same_v<decltype(&HubApi::relay),
                             std::shared_ptr<CallbackApi> (HubApi::*)(std::shared_ptr<CallbackApi>)>);
// extends: the base Api is a base class; every Api is abstract with a virtual destructor.
static_assert(std::is_base_of_v<NamedApi, ProbeApi>);
static_assert(std::is_abstract_v<ProbeApi> && std::has_virtual_destructor_v<ProbeApi>);
// The layers: Stub and Counting are Apis, Skeleton is a capnp server.
static_assert(std::is_base_of_v<ProbeApi, glue::ProbeStub>);
static_assert(std::is_base_of_v<ProbeApi, glue::ProbeCounting>);
static_assert(std::is_base_of_v<Probe::Server, glue::ProbeSkeleton>);
static_assert(std::is_constructible_v<glue::ProbeStub, Probe::Client, kj::WaitScope&>);
static_assert(std::is_constructible_v<glue::ProbeSkeleton, std::shared_ptr<ProbeApi>>);
static_assert(std::is_constructible_v<glue::ProbeSkeleton, std::shared_ptr<ProbeApi>, kj::WaitScope*>);
static_assert(std::is_same_v<decltype(std::declval<glue::ProbeStub&>().client()), Probe::Client&>);
static_assert(std::is_same_v<decltype(std::declval<const glue::ProbeCounting&>().stats()),
                             std::span<const meshswap::glue::CallStats>>);
static_assert(glue::kProbeMethodNames.size() == 14 && glue::kProbeMethodNames[0] == "name");

TEST(ApiShapes, ToggleTakesAKeywordNamedParam) {
  // The param named `default` is spelled default_: the Api compiles and can be implemented.
  struct Toggler final : ProbeApi {
    void name(std::string&) override {}
    void echoScalars(bool, std::int8_t, std::int16_t, std::int32_t, std::int64_t, std::uint8_t,
                     std::uint16_t, std::uint32_t, std::uint64_t, float, double, Color, bool&,
                     std::int8_t&, std::int16_t&, std::int32_t&, std::int64_t&, std::uint8_t&,
                     std::uint16_t&, std::uint32_t&, std::uint64_t&, float&, double&,
                     Color&) override {}
    void echoBlobs(std::string_view, std::span<const std::byte>, std::string&,
                   std::vector<std::byte>&) override {}
    void echoLists(std::span<const std::int8_t>, std::span<const std::int16_t>,
                   std::span<const std::int32_t>, std::span<const std::int64_t>,
                   std::span<const std::uint8_t>, std::span<const std::uint16_t>,
                   std::span<const std::uint32_t>, std::span<const std::uint64_t>,
                   std::span<const float>, std::span<const double>, std::span<const Color>,
                   std::vector<std::int8_t>&, std::vector<std::int16_t>&,
                   std::vector<std::int32_t>&, std::vector<std::int64_t>&,
                   std::vector<std::uint8_t>&, std::vector<std::uint16_t>&,
                   std::vector<std::uint32_t>&, std::vector<std::uint64_t>&,
                   std::vector<float>&, std::vector<double>&, std::vector<Color>&) override {}
    double sum(std::span<const double>) override { return 0; }
    Color classify(std::int64_t) override { return Color::RED; }
    void ping() override {}
    void fail(std::int32_t, std::string_view) override {}
    void failOther(std::string_view) override {}
    std::shared_ptr<CounterApi> openCounter(std::int64_t) override { return nullptr; }
    void openCounterPair(std::int64_t, std::shared_ptr<CounterApi>&,
                         std::shared_ptr<CounterApi>&) override {}
    std::shared_ptr<HubApi> openHub() override { return nullptr; }
    bool toggle(bool default_) override { return !default_; }
    void scale(std::span<const double>, double, std::vector<double>&) override {}
  } toggler;
  ProbeApi& api = toggler;
  EXPECT_TRUE(api.toggle(false));
}

}  // namespace
}  // namespace meshswap::probe
