// The phone-export reader (phyphox, Sensor Logger) on arbitrary bytes: as a zip archive when they
// start like one, else as one sensor CSV; also as a folder holding them beside a valid gyroscope
// file, and as phyphox's meta/time.csv beside a valid export. Any bytes give a Recording or a ReadError,
// nothing else: no crash, no hang, no allocation beyond what the input justifies (a zip that inflates past
// the limit is refused).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "swaylab/devices/reader.h"

namespace {
bool write(const std::string& path, const std::uint8_t* data, std::size_t size) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return false;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    return true;
}
void readOne(const std::string& path, std::size_t limit) {
    swaylab::ReadOptions o;
    o.max_bytes = limit;  // inputs are small: an archive inflating past this is a bomb
    try {
        const swaylab::Recording r = swaylab::readPhoneExport(path, o);
        (void)r.imu->size();
    } catch (const swaylab::ReadError&) {
    }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string dir = "/dev/shm/swaylab-fuzz-phone-" + std::to_string(::getpid());
    static const bool made = [] {
        std::filesystem::create_directories(dir);
        const std::string gyro =
            "\"Time (s)\",\"Gyroscope x (rad/s)\",\"Gyroscope y (rad/s)\",\"Gyroscope z (rad/s)\"\n"
            "0.0E0,1.0E-3,2.0E-3,3.0E-3\n1.0E-2,1.0E-3,2.0E-3,3.0E-3\n2.0E-2,1.0E-3,2.0E-3,3.0E-3\n";
        return write(dir + "/Gyroscope.csv", reinterpret_cast<const std::uint8_t*>(gyro.data()), gyro.size());
    }();
    // A valid phyphox export (worn at the lower back: gravity on +y) whose meta/time.csv is the input.
    static const std::string withMeta = dir + "-meta";
    static const bool madeMeta = [] {
        std::filesystem::create_directories(withMeta + "/meta");
        std::string acc =
            "\"Time (s)\",\"Acceleration x (m/s^2)\",\"Acceleration y (m/s^2)\",\"Acceleration z (m/s^2)\"\n";
        for (int i = 0; i < 50; ++i) acc += std::to_string(i * 0.01) + ",0.01,9.81,0.02\n";
        return write(withMeta + "/Accelerometer.csv", reinterpret_cast<const std::uint8_t*>(acc.data()),
                     acc.size());
    }();
    if (!made || !madeMeta) return 0;
    const bool zip = size >= 4 && data[0] == 'P' && data[1] == 'K';
    const std::string one = dir + (zip ? "/export.zip" : "/Accelerometer.csv");
    if (!write(one, data, size)) return 0;
    readOne(one, 1 << 22);
    if (!zip) readOne(dir, 1 << 22);
    if (!zip && size <= (1 << 16) && write(withMeta + "/meta/time.csv", data, size))
        readOne(withMeta, 1 << 22);
    std::filesystem::remove(one);
    return 0;
}
