#pragma once
#include <stdexcept>
#include <string>

#include "swaylab/core/text.h"

namespace swaylab {

/// Raised inside core for invalid arguments (bad option value, inconsistent lengths) and for a
/// model's refusal (the IMU or anthropometry model), which carries its coded text. Modules turn it
/// into a one-line message at their boundary; it never crosses a thread.
class AnalysisError : public std::runtime_error {
  public:
    explicit AnalysisError(const std::string& what) : std::runtime_error(what), text_(what) {}
    explicit AnalysisError(const char* what) : AnalysisError(std::string(what)) {}
    explicit AnalysisError(const Text& t) : std::runtime_error(t.english()), text_(t) {}
    /// The refusal as a text (coded when it was raised with one).
    const Text& text() const { return text_; }

  private:
    Text text_;
};

}  // namespace swaylab
