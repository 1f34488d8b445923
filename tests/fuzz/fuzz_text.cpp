// Delimited-text reader: any bytes give a Recording or a ReadError, nothing else; the parser fed
// the same bytes in pieces (cut where the input says) gives the same result as all at once; and the
// scalar decimal reader gives the same result as the SSE4.1 one (where the CPU has it).
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "swaylab/devices/reader.h"

namespace {
// The recording, or the error's text.
std::string outcome(const std::string& text, const swaylab::ReadOptions& o, std::size_t piece) {
    try {
        swaylab::Recording r;
        if (piece == 0) {
            r = swaylab::parseDelimitedText(text, "fuzz.csv", o);
        } else {
            swaylab::DelimitedTextParser p("fuzz.csv", o, text.size());
            std::string pending;
            for (std::size_t at = 0; at < text.size();) {
                const std::size_t k = std::min(piece, text.size() - at);
                pending.append(text, at, k);
                at += k;
                pending.erase(0, p.feed(pending, at == text.size()));
            }
            if (text.empty()) p.feed({}, true);
            r = p.finish();
        }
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
    const std::size_t piece = 1 + (size > 1 ? data[1] % 61 : 0);
    const std::string whole = outcome(text, o, 0);
    if (whole != outcome(text, o, piece)) std::abort();  // pieces must not change the result
    static const std::vector<std::string> readers = swaylab::decimalImplementations();
    for (std::size_t i = 1; i < readers.size(); ++i) {  // [0] (the best) read `whole`
        swaylab::useDecimalImplementation(readers[i]);
        const std::string other = outcome(text, o, 0);
        swaylab::useDecimalImplementation("");
        if (whole != other) std::abort();  // nor the decimal reader
    }
    return 0;
}
