// Delimited-text reader: any bytes give a Recording or a ReadError, nothing else.
#include <cstdint>
#include <string>

#include "swaylab/devices/reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        swaylab::ReadOptions o;
        if (size > 0 && data[0] % 3 == 0) o.rate_hz = 100.0;
        swaylab::parseDelimitedText(text, "fuzz.csv", o);
    } catch (const swaylab::ReadError&) {
    }
    return 0;
}
