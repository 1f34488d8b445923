// HDF5 readers (trial file and APDM IMU layout) on arbitrary bytes written to a temporary file.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "swaylab/devices/reader.h"
#include "swaylab/storage/trial_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/dev/shm/swaylab-fuzz-" + std::to_string(::getpid()) + ".h5";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        swaylab::readTrialFile(path);
    } catch (const swaylab::ReadError&) {
    }
    try {
        swaylab::readImuHdf5(path);
    } catch (const swaylab::ReadError&) {
    }
    return 0;
}
