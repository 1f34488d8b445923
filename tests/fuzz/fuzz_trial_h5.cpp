// HDF5 readers (trial file and APDM IMU layout) on damaged files as they come from outside (a file
// given on the command line or imported: parsed in a child process first, whatever its seal),
// structure-aware:
// - every input is sealed again, with the seal it had (the second one for today's files), before it
//   is read (the seal is the SHA-256 of the HDF5 image), so the damage reaches HDF5's own parsing
//   instead of stopping at the seal check, as a file with a forged seal would;
// - the mutator flips bits where HDF5 keeps its structure: the superblock, object headers (OHDR),
//   B-trees (TREE, BTHD, BTIN, BTLF), local and global heaps (HEAP, GCOL), free space (FSHD, FSSE),
//   half of the time; libFuzzer's own mutations otherwise.
#include <openssl/evp.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "swaylab/devices/reader.h"
#include "swaylab/storage/trial_file.h"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace {
constexpr char kSeal[] = "\nSWAYLAB-SEAL sha256 ";
constexpr char kSeal2[] = "\nSWAYLAB-SEAL2 sha256 ";

// The HDF5 image of an input: without a seal line at its end (`second`: it was the second seal).
std::size_t imageSize(const std::uint8_t* data, std::size_t size, bool* second = nullptr) {
    for (const char* magic : {kSeal2, kSeal}) {
        const std::size_t m = std::strlen(magic), sealLen = m + 64 + 1;
        if (size >= sealLen && std::memcmp(data + size - sealLen, magic, m) == 0) {
            if (second) *second = magic == kSeal2;
            return size - sealLen;
        }
    }
    if (second) *second = true;  // no seal (a mutation cut it): today's seal
    return size;
}

std::string sealOf(const std::uint8_t* data, std::size_t size, bool second) {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    EVP_Digest(data, size, md, &n, EVP_sha256(), nullptr);
    static const char* hex = "0123456789abcdef";
    std::string s(second ? kSeal2 : kSeal);
    for (unsigned int i = 0; i < n; ++i) s += hex[md[i] >> 4], s += hex[md[i] & 15];
    return s + "\n";
}
}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                                               unsigned int seed) {
    std::mt19937 rng(seed);
    const std::size_t image = imageSize(data, size);
    if (image < 64 || rng() % 2) return LLVMFuzzerMutate(data, image, maxSize);
    // Where the structures are: the superblock at 0 and every signature found in the image.
    std::vector<std::size_t> at = {0};
    for (const char* sig : {"OHDR", "TREE", "BTHD", "BTIN", "BTLF", "HEAP", "GCOL", "FSHD", "FSSE", "OCHK"})
        for (std::size_t i = 0; i + 4 <= image; ++i)
            if (std::memcmp(data + i, sig, 4) == 0) at.push_back(i);
    const std::size_t flips = 1 + rng() % 3;
    for (std::size_t k = 0; k < flips; ++k) {
        const std::size_t base = at[rng() % at.size()];
        const std::size_t pos = std::min(image - 1, base + rng() % 48);  // within the structure's header
        data[pos] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    }
    // Keep the seal line (sealed again, with the same seal, when it is read).
    return size;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/dev/shm/swaylab-fuzz-" + std::to_string(::getpid()) + ".h5";
    bool second = true;
    const std::size_t image = imageSize(data, size, &second);
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, image, f);
    const std::string seal = sealOf(data, image, second);
    std::fwrite(seal.data(), 1, seal.size(), f);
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
