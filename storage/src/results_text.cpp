#include "swaylab/storage/results_text.h"

#include <charconv>
#include <cmath>

#include "swaylab/core/feature_names.h"
#include "swaylab/core/version.h"

namespace swaylab {

std::string jsonString(const std::string& s) {
    std::string o;
    o.reserve(s.size() + 2);
    o.push_back('"');
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        switch (ch) {
            case '"':
                o += "\\\"";
                break;
            case '\\':
                o += "\\\\";
                break;
            case '\n':
                o += "\\n";
                break;
            case '\r':
                o += "\\r";
                break;
            case '\t':
                o += "\\t";
                break;
            default:
                if (c < 0x20) {
                    char b[8];
                    std::snprintf(b, sizeof b, "\\u%04x", c);
                    o += b;
                } else {
                    o.push_back(ch);  // UTF-8 passes through
                }
        }
    }
    o.push_back('"');
    return o;
}

namespace {

std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    char b[32];
    const auto [p, ec] = std::to_chars(b, b + sizeof b, v);  // shortest round-trip form
    return ec == std::errc() ? std::string(b, p) : "null";
}

// A small writer for nested objects and arrays with one member per line.
class Json {
  public:
    Json(int indent, int level) : indent_(indent), level_(level) {}
    void open(char c) {
        out_.push_back(c);
        first_ = true;
        ++level_;
    }
    void close(char c) {
        --level_;
        if (!first_) newline();
        out_.push_back(c);
        first_ = false;
    }
    void key(const std::string& k) {
        item();
        out_ += jsonString(k);
        out_ += ": ";
    }
    void item() {
        if (!first_) out_.push_back(',');
        newline();
        first_ = false;
    }
    void raw(const std::string& s) { out_ += s; }
    void member(const std::string& k, const std::string& rawValue) {
        key(k);
        raw(rawValue);
    }
    std::string& str() { return out_; }

  private:
    void newline() {
        out_.push_back('\n');
        out_.append(static_cast<std::size_t>(indent_ * level_), ' ');
    }
    std::string out_;
    int indent_, level_;
    bool first_ = true;
};

// A text's arguments as a JSON array (a plain text's value as its one element).
std::string argsJson(const Text& t);

}  // namespace

std::string textJson(const Text& t) {
    if (t.code.empty()) return jsonString(t.value);
    std::string o = "{\"code\": " + jsonString(t.code) + ", \"args\": [";
    for (std::size_t i = 0; i < t.args.size(); ++i) o += (i ? ", " : "") + textJson(t.args[i]);
    return o + "]}";
}

namespace {
std::string argsJson(const Text& t) {
    if (t.code.empty()) return "[" + jsonString(t.value) + "]";
    std::string o = "[";
    for (std::size_t i = 0; i < t.args.size(); ++i) o += (i ? ", " : "") + textJson(t.args[i]);
    return o + "]";
}
}  // namespace

std::string trialResultJsonText(const std::string& input, const std::string& sha256, const TrialResult& r,
                                int indent, const std::string& featureNames) {
    Json j(indent, 1);
    j.open('{');
    j.member("input", jsonString(input));
    j.member("sha256", jsonString(sha256));
    j.member("software_version", jsonString(softwareVersion()));
    j.key("conventions");
    j.open('{');
    for (const auto& [k, v] : r.conventions.describe()) j.member(k, jsonString(v));
    j.close('}');
    j.key("subject");
    j.open('{');
    for (const auto& [k, v] : r.subject) {
        // Numbers stay numbers (height, mass, ...); anything else is text.
        double d = 0;
        const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
        const bool isNumber = !v.empty() && ec == std::errc() && p == v.data() + v.size() && std::isfinite(d);
        j.member(k, isNumber ? number(d) : jsonString(v));
    }
    if (r.pendulum) {
        j.member("com_height_m", number(r.pendulum->d_m));
        j.member("k_ap_per_s2", number(r.pendulum->k_ap()));
        j.member("k_ml_per_s2", number(r.pendulum->k_ml()));
    }
    j.close('}');
    j.key("quality");
    j.open('[');
    for (const auto& f : r.quality.flags) {
        j.item();
        j.open('{');
        j.member("id", jsonString(f.id));
        j.member("severity", jsonString(toString(f.severity)));
        j.member("count", std::to_string(f.count));
        j.member("first_time_s", number(f.first_time));
        // Where its samples are: [start, end) stretches in s on the recording's time axis (first
        // sample at 0), at most kMaxFlagSpans; [] for a flag about the whole trial.
        std::string spans = "[";
        for (const TimeSpan& sp : f.spans) {
            if (spans.size() > 1) spans.append(", ");
            spans.append("[").append(number(sp.start_s)).append(", ").append(number(sp.end_s)).append("]");
        }
        spans.push_back(']');
        j.member("spans_s", spans);
        j.member("message", jsonString(f.message()));
        // The message as its code and arguments (core/text.h), for a translation or a program.
        j.member("code", jsonString(f.text.code));
        j.member("args", argsJson(f.text));
        j.close('}');
    }
    j.close(']');
    j.key("measures");
    j.open('{');
    for (const auto& [id, m] : r.measures.items()) {
        j.key(id);
        j.open('{');
        j.member("value", m.value ? number(*m.value) : "null");
        j.member("unit", jsonString(m.unit));
        if (!m.value) {
            j.member("reason", jsonString(m.reason.english()));
            j.member("reason_code", jsonString(m.reason.code));
            j.member("reason_args", argsJson(m.reason));
        }
        j.close('}');
    }
    j.close('}');
    if (!featureNames.empty()) {
        // The measures again under another tool's names, in its units (core/feature_names.h).
        j.member("feature_names", jsonString(featureNames));
        j.key("features");
        j.open('{');
        for (const NamedFeature& f : namedFeatures(featureNames, r.measures)) {
            j.key(f.name);
            j.open('{');
            j.member("value", f.value ? number(*f.value) : "null");
            j.member("unit", jsonString(f.unit));
            j.member("measure", jsonString(f.measure));
            if (!f.value) j.member("reason", jsonString(f.reason.english()));
            j.close('}');
        }
        j.close('}');
    }
    j.close('}');
    return std::move(j.str());
}

}  // namespace swaylab
