#pragma once
#include <stdexcept>
#include <string>

namespace swaylab {

/// Raised inside core for invalid arguments (bad option value, inconsistent lengths).
/// Modules turn it into a one-line message at their boundary; it never crosses a thread.
class AnalysisError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace swaylab
