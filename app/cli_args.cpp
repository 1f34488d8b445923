#include "cli_args.h"

#include <charconv>
#include <cmath>

namespace swaylab::cli {

std::optional<std::string> Parsed::get(const std::string& n) const {
    auto it = values.find(n);
    if (it == values.end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> Parsed::all(const std::string& n) const {
    std::vector<std::string> out;
    auto [a, b] = values.equal_range(n);
    for (auto it = a; it != b; ++it) out.push_back(it->second);
    return out;
}

std::optional<double> Parsed::number(const std::string& n) const {
    auto v = get(n);
    if (!v) return std::nullopt;
    double d = 0;
    auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), d);
    if (ec != std::errc() || p != v->data() + v->size() || !std::isfinite(d))
        throw UsageError("--" + n + ": expected a number, got '" + *v + "'");
    return d;
}

Parsed parse(const std::string& command, const std::vector<std::string>& args,
             const std::vector<OptionSpec>& spec) {
    Parsed p;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--") {  // the end of the options: every argument after it is positional
            p.positional.insert(p.positional.end(), args.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                                args.end());
            break;
        }
        if (a.size() > 2 && a.rfind("--", 0) == 0) {
            std::string name = a.substr(2), value;
            bool inlineValue = false;
            if (auto eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                inlineValue = true;
            }
            const OptionSpec* s = nullptr;
            for (const auto& o : spec)
                if (o.name == name) s = &o;
            if (!s)
                throw UsageError(command + ": unknown option --" + name + " (see swaylab-cli " + command +
                                 " --help)");
            if (s->takesValue && !inlineValue) {
                if (i + 1 >= args.size()) throw UsageError(command + ": --" + name + " needs a value");
                value = args[++i];
            } else if (!s->takesValue && inlineValue) {
                throw UsageError(command + ": --" + name + " takes no value");
            }
            if (!s->repeatable && p.has(name)) throw UsageError(command + ": --" + name + " given twice");
            p.values.emplace(name, value);
        } else {
            p.positional.push_back(a);
        }
    }
    return p;
}

}  // namespace swaylab::cli
