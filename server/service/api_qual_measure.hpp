#pragma once
// ApiQualMeasure: a QualMeasure of the IDL (any process's, through its Api) as the kernels'
// swap::QualMeasure. should_minimize() is asked once, when it is made.
#include <memory>

#include "criteria/criterion.hpp"
#include "swap.glue.hpp"

namespace meshswap::service {

class ApiQualMeasure final : public swap::QualMeasure {
 public:
  explicit ApiQualMeasure(std::shared_ptr<idl::glue::QualMeasureApi> measure)
      : measure_(std::move(measure)), minimize_(measure_->shouldMinimize()) {}

  double calc_quality(std::span<const std::array<double, 3>> cell) const override {
    coords_.clear();
    for (const auto& p : cell) coords_.insert(coords_.end(), p.begin(), p.end());
    return measure_->calcQuality(coords_);
  }
  bool should_minimize() const override { return minimize_; }

 private:
  std::shared_ptr<idl::glue::QualMeasureApi> measure_;
  bool minimize_;
  mutable std::vector<double> coords_;
};

}  // namespace meshswap::service
