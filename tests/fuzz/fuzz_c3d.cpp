// C3D reader: any bytes give a parsed file or a ReadError; allocations stay bounded by the input.
#include <cstdint>
#include <string>

#include "swaylab/devices/c3d_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        swaylab::parseC3d(bytes, "fuzz.c3d", 20.0);
    } catch (const swaylab::ReadError&) {
    }
    return 0;
}
