#pragma once
// Minimal, strict argument parsing for swaylab-cli: unknown options are usage errors (exit 2).
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swaylab::cli {

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct OptionSpec {
    std::string name;  // without "--"
    bool takesValue;
    bool repeatable = false;
};

struct Parsed {
    std::vector<std::string> positional;
    std::multimap<std::string, std::string> values;
    bool has(const std::string& n) const { return values.count(n) > 0; }
    std::optional<std::string> get(const std::string& n) const;
    std::vector<std::string> all(const std::string& n) const;
    std::optional<double> number(const std::string& n) const;  // throws UsageError when not a number
};

Parsed parse(const std::string& command, const std::vector<std::string>& args,
             const std::vector<OptionSpec>& spec);

}  // namespace swaylab::cli
