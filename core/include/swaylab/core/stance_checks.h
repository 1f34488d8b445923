#pragma once
// The checks a guided trial runs on the vertical load as samples arrive: a steady weight before the
// trial, a step off the plate and a foot lifted during it. Pure streaming detectors, fed one sample
// at a time (the same code for real time and for a simulator faster than real time).
#include <cstddef>
#include <optional>

namespace swaylab {

/// A steady load near the body weight for `window` samples in a row.
class SteadyWeightDetector {
  public:
    /// bodyWeightN <= 0: the weight is unknown, any load of at least minLoadN counts.
    SteadyWeightDetector(double bodyWeightN, double tolerance, double minLoadN, std::size_t window);
    /// The mean load [N] of the window once `window` consecutive samples were within
    /// |load − weight| <= tolerance·weight; nothing before.
    std::optional<double> feed(double loadN);
    void reset();

  private:
    double weight_, tolerance_, minLoad_;
    std::size_t window_, count_ = 0;
    double sum_ = 0;
};

/// The subject off the plate: the load below fraction·weight for minRun samples in a row.
class StepOffDetector {
  public:
    StepOffDetector(double bodyWeightN, double fraction, std::size_t minRun);
    /// When the run reaches minRun: how many samples back it began (the sample fed is the last of
    /// it, so the step-off began at the current index + 1 − the returned count).
    std::optional<std::size_t> feed(double loadN);
    void reset() { run_ = 0; }

  private:
    double threshold_;
    std::size_t minRun_, run_ = 0;
};

/// One foot lifted: the left or right share of the load below fraction·load for minRun samples.
class FootLiftDetector {
  public:
    enum class Side { Left, Right };
    struct Lift {
        Side side;        // the side last seen lifted (right when both are)
        std::size_t run;  // samples back to the run's first
    };
    FootLiftDetector(double fraction, std::size_t minRun);
    std::optional<Lift> feed(double totalN, double leftN, double rightN);
    void reset() { run_ = 0; }

  private:
    double fraction_;
    std::size_t minRun_, run_ = 0;
    Side side_ = Side::Left;
};

}  // namespace swaylab
