// The acquisition journal's reader (recovery after a crash) on arbitrary bytes: a damaged journal
// is refused or read up to its damage, never a crash, a hang or an allocation beyond the input.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "swaylab/devices/reader.h"
#include "swaylab/storage/journal.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/dev/shm/swaylab-fuzz-" + std::to_string(::getpid()) + ".part";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        const swaylab::RecoveredJournal j = swaylab::readJournal(path);
        (void)j.recording.samples();
    } catch (const swaylab::ReadError&) {
    }
    return 0;
}
