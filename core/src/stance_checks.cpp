#include "swaylab/core/stance_checks.h"

#include <cmath>

namespace swaylab {

SteadyWeightDetector::SteadyWeightDetector(double bodyWeightN, double tolerance, double minLoadN,
                                           std::size_t window)
    : weight_(bodyWeightN), tolerance_(tolerance), minLoad_(minLoadN), window_(window < 1 ? 1 : window) {}

std::optional<double> SteadyWeightDetector::feed(double loadN) {
    const bool ok = weight_ > 0 ? std::abs(loadN - weight_) <= tolerance_ * weight_ : loadN >= minLoad_;
    if (!ok) {
        reset();
        return std::nullopt;
    }
    sum_ += loadN;
    if (++count_ < window_) return std::nullopt;
    return sum_ / static_cast<double>(count_);
}

void SteadyWeightDetector::reset() {
    count_ = 0;
    sum_ = 0;
}

StepOffDetector::StepOffDetector(double bodyWeightN, double fraction, std::size_t minRun)
    : threshold_(fraction * bodyWeightN), minRun_(minRun < 1 ? 1 : minRun) {}

std::optional<std::size_t> StepOffDetector::feed(double loadN) {
    run_ = loadN < threshold_ ? run_ + 1 : 0;
    if (run_ >= minRun_) return run_;
    return std::nullopt;
}

FootLiftDetector::FootLiftDetector(double fraction, std::size_t minRun)
    : fraction_(fraction), minRun_(minRun < 1 ? 1 : minRun) {}

std::optional<FootLiftDetector::Lift> FootLiftDetector::feed(double totalN, double leftN, double rightN) {
    if (!(totalN > 0)) return std::nullopt;
    const bool leftUp = leftN < fraction_ * totalN;
    const bool rightUp = rightN < fraction_ * totalN;
    run_ = leftUp || rightUp ? run_ + 1 : 0;
    if (leftUp) side_ = Side::Left;
    if (rightUp) side_ = Side::Right;
    if (run_ >= minRun_) return Lift{side_, run_};
    return std::nullopt;
}

}  // namespace swaylab
