#pragma once
// The JSON form of a result (the `analyze --json` contract): the one writer, used by `analyze` and,
// through results_json.h, by every Qt caller.
#include <string>

#include "swaylab/core/analysis.h"

namespace swaylab {

/// {"input", "sha256", "software_version", "conventions", "subject", "quality", "measures"} as JSON
/// text; nested lines are indented by `indent` spaces per level (the object itself starts at level 1,
/// as an element of the "trials" array). Numbers are the shortest text that reads back to the same
/// double; non-finite numbers are null. With `featureNames` (a scheme of core/feature_names.h, e.g.
/// "quijoux2021"), also "feature_names" and "features": {name: {"value", "unit", "measure"}}, each
/// measure under the tool's name in the tool's units.
std::string trialResultJsonText(const std::string& input, const std::string& sha256, const TrialResult& r,
                                int indent = 4, const std::string& featureNames = {});
/// A coded text as compact JSON: {"code": "low_fz", "args": ["12", "20"]} (an argument may be such
/// an object itself); a plain value as a JSON string.
std::string textJson(const Text& t);
/// `s` as a JSON string literal, quotes included.
std::string jsonString(const std::string& s);

}  // namespace swaylab
