#pragma once
// Implementations of the probe's Apis for the tests: they echo, compute, record and fail
// exactly as glue_probe.capnp documents.
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "glue_probe.glue.hpp"
#include "glue_probe_base.glue.hpp"

namespace meshswap::probe::testing {

using base::Color;
using base::glue::CallbackApi;
using glue::CounterApi;
using glue::HubApi;
using meshswap::glue::ApiError;
using meshswap::glue::ErrorCode;

template <class T>
void assign(std::vector<T>& out, std::span<const T> in) {
  out.assign(in.begin(), in.end());
}

class CounterImpl final : public CounterApi {
 public:
  explicit CounterImpl(std::int64_t start) : total_(start) {}

  std::int64_t add(std::int64_t amount) override {
    raise_push_failure();
    if (amount < 0) {
      throw ApiError(ErrorCode::invalid_argument, "negative amount " + std::to_string(amount));
    }
    return total_ += amount;
  }

  // A failed push is kept and raised by every later call: the stub may see a streaming
  // call's failure only after its next call's answer.
  void push(std::int64_t amount) override {
    raise_push_failure();
    if (amount < 0) {
      push_failure_ = "negative amount " + std::to_string(amount);
      raise_push_failure();
    }
    total_ += amount;
  }

  std::int64_t total() const { return total_; }

 private:
  void raise_push_failure() const {
    if (!push_failure_.empty()) throw ApiError(ErrorCode::invalid_argument, "a push failed: " + push_failure_);
  }

  std::int64_t total_;
  std::string push_failure_;  // empty: no push has failed
};

/// Records every call; says "stop" at index `stop_at`, and turns down negative weights.
class RecordingCallback final : public CallbackApi {
 public:
  explicit RecordingCallback(std::uint32_t stop_at = std::numeric_limits<std::uint32_t>::max())
      : stop_at_(stop_at) {}

  bool onItem(std::uint32_t index, double weight) override {
    calls.emplace_back(index, weight);
    return index != stop_at_ && weight >= 0;
  }

  std::vector<std::pair<std::uint32_t, double>> calls;

 private:
  std::uint32_t stop_at_;
};

class HubImpl final : public HubApi {
 public:
  std::uint32_t visit(std::shared_ptr<CallbackApi> callback, std::uint32_t count) override {
    std::uint32_t visited = 0;
    while (visited < count) {
      const std::uint32_t index = visited++;
      if (!callback->onItem(index, index / 2.0)) break;
    }
    return visited;
  }

  void visitWeights(std::shared_ptr<CallbackApi> callback, std::span<const double> weights,
                    std::vector<std::uint32_t>& accepted, std::string& summary) override {
    accepted.clear();
    for (std::uint32_t i = 0; i < weights.size(); ++i) {
      if (callback->onItem(i, weights[i])) accepted.push_back(i);
    }
    summary = std::to_string(accepted.size()) + " of " + std::to_string(weights.size());
  }

  std::int64_t addAll(std::shared_ptr<CounterApi> counter,
                      std::span<const std::int64_t> amounts) override {
    std::int64_t total = 0;
    for (std::int64_t amount : amounts) total = counter->add(amount);
    return total;
  }

  std::shared_ptr<CallbackApi> relay(std::shared_ptr<CallbackApi> callback) override {
    return callback;
  }
};

class ProbeImpl final : public glue::ProbeApi {
 public:
  void name(std::string& name) override { name = "probe"; }

  void echoScalars(bool flag, std::int8_t i8, std::int16_t i16, std::int32_t i32,
                   std::int64_t i64, std::uint8_t u8, std::uint16_t u16, std::uint32_t u32,
                   std::uint64_t u64, float f32, double f64, Color color, bool& flagOut,
                   std::int8_t& i8Out, std::int16_t& i16Out, std::int32_t& i32Out,
                   std::int64_t& i64Out, std::uint8_t& u8Out, std::uint16_t& u16Out,
                   std::uint32_t& u32Out, std::uint64_t& u64Out, float& f32Out, double& f64Out,
                   Color& colorOut) override {
    flagOut = flag;
    i8Out = i8;
    i16Out = i16;
    i32Out = i32;
    i64Out = i64;
    u8Out = u8;
    u16Out = u16;
    u32Out = u32;
    u64Out = u64;
    f32Out = f32;
    f64Out = f64;
    colorOut = color;
  }

  void echoBlobs(std::string_view text, std::span<const std::byte> bytes, std::string& textOut,
                 std::vector<std::byte>& bytesOut) override {
    textOut.assign(text);
    assign(bytesOut, bytes);
  }

  void echoLists(std::span<const std::int8_t> i8s, std::span<const std::int16_t> i16s,
                 std::span<const std::int32_t> i32s, std::span<const std::int64_t> i64s,
                 std::span<const std::uint8_t> u8s, std::span<const std::uint16_t> u16s,
                 std::span<const std::uint32_t> u32s, std::span<const std::uint64_t> u64s,
                 std::span<const float> f32s, std::span<const double> f64s,
                 std::span<const Color> colors, std::vector<std::int8_t>& i8sOut,
                 std::vector<std::int16_t>& i16sOut, std::vector<std::int32_t>& i32sOut,
                 std::vector<std::int64_t>& i64sOut, std::vector<std::uint8_t>& u8sOut,
                 std::vector<std::uint16_t>& u16sOut, std::vector<std::uint32_t>& u32sOut,
                 std::vector<std::uint64_t>& u64sOut, std::vector<float>& f32sOut,
                 std::vector<double>& f64sOut, std::vector<Color>& colorsOut) override {
    assign(i8sOut, i8s);
    assign(i16sOut, i16s);
    assign(i32sOut, i32s);
    assign(i64sOut, i64s);
    assign(u8sOut, u8s);
    assign(u16sOut, u16s);
    assign(u32sOut, u32s);
    assign(u64sOut, u64s);
    assign(f32sOut, f32s);
    assign(f64sOut, f64s);
    assign(colorsOut, colors);
  }

  double sum(std::span<const double> values) override {
    return std::accumulate(values.begin(), values.end(), 0.0);
  }

  Color classify(std::int64_t value) override {
    return value < 0 ? Color::RED : value == 0 ? Color::GREEN : Color::BLUE;
  }

  void ping() override { ++pings; }

  void fail(std::int32_t code, std::string_view message) override {
    throw ApiError(code, std::string(message));
  }

  void failOther(std::string_view message) override {
    throw std::runtime_error(std::string(message));
  }

  std::shared_ptr<CounterApi> openCounter(std::int64_t start) override {
    counters.push_back(std::make_shared<CounterImpl>(start));
    return counters.back();
  }

  void openCounterPair(std::int64_t start, std::shared_ptr<CounterApi>& first,
                       std::shared_ptr<CounterApi>& second) override {
    first = openCounter(start);
    second = openCounter(start);
  }

  std::shared_ptr<HubApi> openHub() override { return hub; }

  bool toggle(bool default_) override { return !default_; }

  void scale(std::span<const double> values, double factor, std::vector<double>& scaled) override {
    scaled.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) scaled[i] = values[i] * factor;
  }

  int pings = 0;
  std::vector<std::shared_ptr<CounterImpl>> counters;  // every counter opened, in order
  std::shared_ptr<HubImpl> hub = std::make_shared<HubImpl>();
};

}  // namespace meshswap::probe::testing
