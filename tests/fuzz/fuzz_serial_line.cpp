// Serial line protocol: the grammar and the decoder (header validation, sequence numbers), fed the
// input as lines.
#include <cstdint>
#include <string_view>

#include "swaylab/devices/serial_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    swaylab::serial::parseLine(in);
    swaylab::serial::Decoder d;
    for (std::size_t b = 0; b < in.size();) {
        std::size_t e = in.find('\n', b);
        if (e == std::string_view::npos) e = in.size();
        d.feed(in.substr(b, e - b));
        b = e + 1;
    }
    d.takeBlock();
    return 0;
}
