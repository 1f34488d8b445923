// Serial line protocol parser.
#include <cstdint>

#include "swaylab/devices/serial_device.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    swaylab::parseSerialLine(QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)));
    return 0;
}
