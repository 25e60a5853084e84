// Values through every layer (stub -> capnp -> skeleton -> impl and back), on both linkages:
// each must arrive exactly as sent, bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>
#include <random>

#include "probe_connection.hpp"
#include "probe_impls.hpp"

namespace meshswap::probe::testing {
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <class T>
std::vector<T> random_values(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 bits(seed);
  std::vector<T> values(count);
  for (T& value : values) {
    const std::uint64_t word = bits();
    std::memcpy(&value, &word, sizeof(T));  // any bit pattern, NaNs included
  }
  return values;
}

/// Every list of echoLists, with its echo.
struct Lists {
  std::vector<std::int8_t> i8s;
  std::vector<std::int16_t> i16s;
  std::vector<std::int32_t> i32s;
  std::vector<std::int64_t> i64s;
  std::vector<std::uint8_t> u8s;
  std::vector<std::uint16_t> u16s;
  std::vector<std::uint32_t> u32s;
  std::vector<std::uint64_t> u64s;
  std::vector<float> f32s;
  std::vector<double> f64s;
  std::vector<Color> colors;

  static Lists random(std::size_t count, std::uint64_t seed) {
    Lists lists;
    lists.i8s = random_values<std::int8_t>(count, seed);
    lists.i16s = random_values<std::int16_t>(count, seed + 1);
    lists.i32s = random_values<std::int32_t>(count, seed + 2);
    lists.i64s = random_values<std::int64_t>(count, seed + 3);
    lists.u8s = random_values<std::uint8_t>(count, seed + 4);
    lists.u16s = random_values<std::uint16_t>(count, seed + 5);
    lists.u32s = random_values<std::uint32_t>(count, seed + 6);
    lists.u64s = random_values<std::uint64_t>(count, seed + 7);
    lists.f32s = random_values<float>(count, seed + 8);
    lists.f64s = random_values<double>(count, seed + 9);
    for (std::size_t i = 0; i < count; ++i) lists.colors.push_back(static_cast<Color>(i % 3));
    return lists;
  }

  Lists echo(glue::ProbeApi& api) const {
    Lists out;
    api.echoLists(i8s, i16s, i32s, i64s, u8s, u16s, u32s, u64s, f32s, f64s, colors, out.i8s,
                  out.i16s, out.i32s, out.i64s, out.u8s, out.u16s, out.u32s, out.u64s, out.f32s,
                  out.f64s, out.colors);
    return out;
  }

  void expect_same_bits(const Lists& other) const {
    EXPECT_TRUE(same_bits(i8s, other.i8s));
    EXPECT_TRUE(same_bits(i16s, other.i16s));
    EXPECT_TRUE(same_bits(i32s, other.i32s));
    EXPECT_TRUE(same_bits(i64s, other.i64s));
    EXPECT_TRUE(same_bits(u8s, other.u8s));
    EXPECT_TRUE(same_bits(u16s, other.u16s));
    EXPECT_TRUE(same_bits(u32s, other.u32s));
    EXPECT_TRUE(same_bits(u64s, other.u64s));
    EXPECT_TRUE(same_bits(f32s, other.f32s));
    EXPECT_TRUE(same_bits(f64s, other.f64s));
    EXPECT_EQ(colors, other.colors);
  }
};

class RoundTrip : public ::testing::TestWithParam<Linkage> {
 protected:
  std::shared_ptr<ProbeImpl> impl = std::make_shared<ProbeImpl>();
  ProbeConnection connection{GetParam(), impl};
  glue::ProbeApi& api = connection.stub();
};

TEST_P(RoundTrip, ScalarsAtTheirExtremesComeBackBitForBit) {
  const float f32 = std::numeric_limits<float>::denorm_min();
  const double f64 = std::bit_cast<double>(0x7ff8deadbeefcafeull);  // a NaN with a payload
  bool flag{};
  std::int8_t i8{};
  std::int16_t i16{};
  std::int32_t i32{};
  std::int64_t i64{};
  std::uint8_t u8{};
  std::uint16_t u16{};
  std::uint32_t u32{};
  std::uint64_t u64{};
  float f32_out{};
  double f64_out{};
  Color color{};
  api.echoScalars(true, INT8_MIN, INT16_MAX, INT32_MIN, INT64_MAX, UINT8_MAX, 0xbeef, UINT32_MAX,
                  0xfedcba9876543210ull, f32, f64, Color::BLUE, flag, i8, i16, i32, i64, u8, u16,
                  u32, u64, f32_out, f64_out, color);
  EXPECT_TRUE(flag);
  EXPECT_EQ(i8, INT8_MIN);
  EXPECT_EQ(i16, INT16_MAX);
  EXPECT_EQ(i32, INT32_MIN);
  EXPECT_EQ(i64, INT64_MAX);
  EXPECT_EQ(u8, UINT8_MAX);
  EXPECT_EQ(u16, 0xbeef);
  EXPECT_EQ(u32, UINT32_MAX);
  EXPECT_EQ(u64, 0xfedcba9876543210ull);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(f32_out), std::bit_cast<std::uint32_t>(f32));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(f64_out), 0x7ff8deadbeefcafeull);
  EXPECT_EQ(color, Color::BLUE);

  api.echoScalars(false, 0, 0, 0, 0, 0, 0, 0, 0, -0.0f, -0.0, Color::RED, flag, i8, i16, i32, i64,
                  u8, u16, u32, u64, f32_out, f64_out, color);
  EXPECT_FALSE(flag);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(f64_out), std::bit_cast<std::uint64_t>(-0.0));
  EXPECT_EQ(std::bit_cast<std::uint32_t>(f32_out), std::bit_cast<std::uint32_t>(-0.0f));
  EXPECT_EQ(color, Color::RED);
}

TEST_P(RoundTrip, TextAndDataComeBackExactly) {
  std::vector<std::byte> every_byte;
  for (int b = 0; b < 256; ++b) every_byte.push_back(static_cast<std::byte>(b));
  const std::string text = std::string("h\xc3\xa9llo, ") + '\0' + " after a NUL";
  std::string text_out = "stale and longer than what comes back";
  std::vector<std::byte> bytes_out(1000, std::byte{7});
  api.echoBlobs(text, every_byte, text_out, bytes_out);
  EXPECT_EQ(text_out, text);
  EXPECT_EQ(bytes_out, every_byte);

  api.echoBlobs("", {}, text_out, bytes_out);
  EXPECT_EQ(text_out, "");
  EXPECT_TRUE(bytes_out.empty());
}

TEST_P(RoundTrip, EmptyListsComeBackEmpty) {
  const Lists empty;
  Lists out = Lists::random(5, 1);  // stale contents, to be replaced
  empty.echo(api).expect_same_bits(empty);
  api.echoLists({}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, out.i8s, out.i16s, out.i32s, out.i64s,
                out.u8s, out.u16s, out.u32s, out.u64s, out.f32s, out.f64s, out.colors);
  out.expect_same_bits(empty);  // the out-parameters were resized, not appended to
}

TEST_P(RoundTrip, ListsOfAHundredThousandComeBackBitForBit) {
  const Lists sent = Lists::random(100'000, 42);
  sent.echo(api).expect_same_bits(sent);
  const Lists smaller = Lists::random(3, 7);  // the skeleton's work arrays shrink again
  smaller.echo(api).expect_same_bits(smaller);
}

TEST_P(RoundTrip, ASingleScalarResultIsTheReturnValue) {
  const std::vector<double> values = {0.1, 0.2, 0.3, 1e300, -1e300};
  EXPECT_EQ(api.sum(values), ((((0.1 + 0.2) + 0.3) + 1e300) - 1e300));
  EXPECT_EQ(api.sum({}), 0.0);
}

TEST_P(RoundTrip, ASingleEnumResultIsTheReturnValue) {
  EXPECT_EQ(api.classify(-5), Color::RED);
  EXPECT_EQ(api.classify(0), Color::GREEN);
  EXPECT_EQ(api.classify(INT64_MAX), Color::BLUE);
}

TEST_P(RoundTrip, AVoidCallReachesTheImplementation) {
  api.ping();
  api.ping();
  EXPECT_EQ(impl->pings, 2);
}

TEST_P(RoundTrip, AnInheritedMethodReachesTheImplementation) {
  std::string name = "not yet";
  api.name(name);
  EXPECT_EQ(name, "probe");
  base::glue::NamedApi& as_base = connection.stub();
  as_base.name(name);
  EXPECT_EQ(name, "probe");
}

TEST_P(RoundTrip, AKeywordNamedParamArrives) {
  EXPECT_FALSE(api.toggle(true));
  EXPECT_TRUE(api.toggle(false));
}

TEST_P(RoundTrip, TheMethodAddedWithoutHandWrittenGlueWorksThroughEveryLayer) {
  const std::vector<double> values = {1.5, -2.0, 1e-310};
  const auto times = [&](double factor) {
    std::vector<double> expected;
    for (double value : values) expected.push_back(value * factor);
    return expected;
  };
  std::vector<double> scaled(17, 9.0);
  api.scale(values, 2.0, scaled);  // stub -> capnp -> skeleton -> impl
  EXPECT_EQ(scaled, times(2.0));
  glue::ProbeCounting counting(api);  // counting -> stub -> ...
  counting.scale(values, -1.0, scaled);
  EXPECT_EQ(scaled, times(-1.0));
  EXPECT_EQ(counting.stats()[13].name, "scale");
  EXPECT_EQ(counting.stats()[13].calls, 1u);
  impl->scale(values, 0.5, scaled);  // the Api itself, bypassing the glue
  EXPECT_EQ(scaled, times(0.5));
}

INSTANTIATE_TEST_SUITE_P(Linkages, RoundTrip, ::testing::Values(Linkage::local, Linkage::two_party),
                         [](const auto& test) { return linkage_name(test.param); });

}  // namespace
}  // namespace meshswap::probe::testing
