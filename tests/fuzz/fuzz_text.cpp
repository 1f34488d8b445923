// Delimited-text reader: any bytes give a Recording or a ReadError, nothing else (no crash, no
// other exception, no hang), and the same bytes read twice give the same recording.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "swaylab/devices/reader.h"

namespace {
// The recording, or the error's text.
std::string outcome(const std::string& text, const swaylab::ReadOptions& o) {
    try {
        const swaylab::Recording r = swaylab::parseDelimitedText(text, "fuzz.csv", o);
        std::string s = std::to_string(r.samples()) + " " + std::to_string(r.fs);
        for (const auto* v : {&r.time, &r.cop_ap, &r.cop_ml})
            s.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(double));
        for (const auto& pl : r.plates)
            for (const auto* v : {&pl.fx, &pl.fy, &pl.fz, &pl.mx, &pl.my, &pl.mz})
                s.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(double));
        return s;
    } catch (const swaylab::ReadError& e) {
        return std::string("error: ") + e.what();
    }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    swaylab::ReadOptions o;
    if (size > 0 && data[0] % 3 == 0) o.rate_hz = 100.0;
    if (outcome(text, o) != outcome(text, o)) std::abort();
    return 0;
}
