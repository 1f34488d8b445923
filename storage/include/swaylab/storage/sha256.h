#pragma once
// SHA-256 (FIPS 180-4), the digest recorded for every input file ("sha256" in the JSON contract).
// The compression function uses the x86 SHA extensions where the processor has them (~2 GB/s on the
// CI machine) and a portable implementation otherwise; both are tested against the FIPS 180-4
// examples and against each other.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace swaylab {

class Sha256 {
  public:
    Sha256();
    void update(const void* data, std::size_t size);
    std::array<std::uint8_t, 32> finish();  // the object must not be updated afterwards

    /// Which compression function runs: "sha-ni" or "portable". forcePortable is for the tests.
    static const char* implementation();
    static void forcePortable(bool on);

  private:
    std::uint32_t state_[8];
    std::uint64_t length_ = 0;  // bytes
    std::uint8_t buffer_[64];
    std::size_t buffered_ = 0;
};

/// Lower-case hex digest of bytes in memory.
std::string sha256Hex(std::string_view bytes);
std::string toHex(const std::array<std::uint8_t, 32>& digest);

}  // namespace swaylab
