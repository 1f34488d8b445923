// SHA-256 after FIPS 180-4 §6.2. The SHA-NI path follows the instruction semantics in Intel's
// "Intel SHA Extensions" white paper (Gulley et al., 2013): the state is kept as (A,B,E,F) and
// (C,D,G,H), two rounds per SHA256RNDS2, the message schedule by SHA256MSG1/SHA256MSG2.
#include "swaylab/storage/sha256.h"

#include "swaylab/core/cpu_features.h"

#include <atomic>
#include <cstring>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define SWAYLAB_SHA_NI 1
#endif

namespace swaylab {

namespace {

constexpr std::uint32_t K[64] = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

inline std::uint32_t rotr(std::uint32_t x, int n) {
    return (x >> n) | (x << (32 - n));
}

void compressPortable(std::uint32_t s[8], const std::uint8_t* p, std::size_t blocks) {
    for (; blocks--; p += 64) {
        std::uint32_t w[64];
        for (int t = 0; t < 16; ++t)
            w[t] = std::uint32_t{p[4 * t]} << 24 | std::uint32_t{p[4 * t + 1]} << 16 |
                   std::uint32_t{p[4 * t + 2]} << 8 | std::uint32_t{p[4 * t + 3]};
        for (int t = 16; t < 64; ++t) {
            const std::uint32_t s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >> 3);
            const std::uint32_t s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >> 10);
            w[t] = w[t - 16] + s0 + w[t - 7] + s1;
        }
        std::uint32_t a = s[0], b = s[1], c = s[2], d = s[3], e = s[4], f = s[5], g = s[6], h = s[7];
        for (int t = 0; t < 64; ++t) {
            const std::uint32_t t1 =
                h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + K[t] + w[t];
            const std::uint32_t t2 = (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
            h = g, g = f, f = e, e = d + t1, d = c, c = b, b = a, a = t1 + t2;
        }
        s[0] += a, s[1] += b, s[2] += c, s[3] += d, s[4] += e, s[5] += f, s[6] += g, s[7] += h;
    }
}

#ifdef SWAYLAB_SHA_NI
__attribute__((target("sha,sse4.1,ssse3"))) void compressShaNi(std::uint32_t s[8], const std::uint8_t* p,
                                                               std::size_t blocks) {
    const __m128i bswap = _mm_set_epi64x(0x0c0d0e0f08090a0bULL, 0x0405060700010203ULL);
    __m128i tmp = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s));      // A B C D
    __m128i st1 = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 4));  // E F G H
    tmp = _mm_shuffle_epi32(tmp, 0xB1);                                      // C D A B
    st1 = _mm_shuffle_epi32(st1, 0x1B);                                      // H G F E
    __m128i st0 = _mm_alignr_epi8(tmp, st1, 8);                              // A B E F
    st1 = _mm_blend_epi16(st1, tmp, 0xF0);                                   // C D G H
    for (; blocks--; p += 64) {
        const __m128i save0 = st0, save1 = st1;
        __m128i m[4];
        // Fully unrolled, so that m[] lives in registers: GCC's -O2 kept this loop, with m[] in
        // memory and its indices computed per group, and hashed ~15 % slower (1.47 → 1.69 GB/s).
#pragma GCC unroll 16
        for (int g = 0; g < 16; ++g) {
            __m128i& x = m[g & 3];
            if (g < 4) {
                x = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * g)), bswap);
            } else {
                // X_g = msg2(msg1(X_{g−4}, X_{g−3}) + [X_{g−2}[1..3], X_{g−1}[0]], X_{g−1})
                const __m128i prev = m[(g + 3) & 3], prev2 = m[(g + 2) & 3];
                x = _mm_sha256msg2_epu32(
                    _mm_add_epi32(_mm_sha256msg1_epu32(x, m[(g + 1) & 3]), _mm_alignr_epi8(prev, prev2, 4)),
                    prev);
            }
            __m128i wk = _mm_add_epi32(x, _mm_loadu_si128(reinterpret_cast<const __m128i*>(K + 4 * g)));
            st1 = _mm_sha256rnds2_epu32(st1, st0, wk);
            wk = _mm_shuffle_epi32(wk, 0x0E);
            st0 = _mm_sha256rnds2_epu32(st0, st1, wk);
        }
        st0 = _mm_add_epi32(st0, save0);
        st1 = _mm_add_epi32(st1, save1);
    }
    tmp = _mm_shuffle_epi32(st0, 0x1B);     // F E B A
    st1 = _mm_shuffle_epi32(st1, 0xB1);     // D C H G
    st0 = _mm_blend_epi16(tmp, st1, 0xF0);  // D C B A
    st1 = _mm_alignr_epi8(st1, tmp, 8);     // H G F E
    _mm_storeu_si128(reinterpret_cast<__m128i*>(s), st0);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(s + 4), st1);
}

#endif

std::atomic<bool> g_forcePortable{false};

bool useShaNi() {
#ifdef SWAYLAB_SHA_NI
    static const bool has = cpu::hasShaNi();
    return has && !g_forcePortable.load(std::memory_order_relaxed);
#else
    return false;
#endif
}

void compress(std::uint32_t s[8], const std::uint8_t* p, std::size_t blocks) {
#ifdef SWAYLAB_SHA_NI
    if (useShaNi()) return compressShaNi(s, p, blocks);
#endif
    compressPortable(s, p, blocks);
}

}  // namespace

Sha256::Sha256()
    : state_{0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19} {
}

void Sha256::update(const void* data, std::size_t size) {
    auto p = static_cast<const std::uint8_t*>(data);
    length_ += size;
    if (buffered_) {
        const std::size_t take = std::min(size, 64 - buffered_);
        std::memcpy(buffer_ + buffered_, p, take);
        buffered_ += take, p += take, size -= take;
        if (buffered_ < 64) return;
        compress(state_, buffer_, 1);
        buffered_ = 0;
    }
    if (size >= 64) {
        compress(state_, p, size / 64);
        p += size / 64 * 64;
        size %= 64;
    }
    std::memcpy(buffer_, p, size);
    buffered_ = size;
}

std::array<std::uint8_t, 32> Sha256::finish() {
    const std::uint64_t bits = length_ * 8;
    std::uint8_t pad[72] = {0x80};
    const std::size_t padLen = (buffered_ < 56 ? 56 : 120) - buffered_;
    for (int i = 0; i < 8; ++i) pad[padLen + i] = static_cast<std::uint8_t>(bits >> (56 - 8 * i));
    update(pad, padLen + 8);
    std::array<std::uint8_t, 32> out{};
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 4; ++j) out[4 * i + j] = static_cast<std::uint8_t>(state_[i] >> (24 - 8 * j));
    return out;
}

const char* Sha256::implementation() {
    return useShaNi() ? "sha-ni" : "portable";
}
void Sha256::forcePortable(bool on) {
    g_forcePortable.store(on);
}

std::string toHex(const std::array<std::uint8_t, 32>& d) {
    static const char* hex = "0123456789abcdef";
    std::string s(64, '0');
    for (std::size_t i = 0; i < 32; ++i) {
        s[2 * i] = hex[d[i] >> 4];
        s[2 * i + 1] = hex[d[i] & 15];
    }
    return s;
}

std::string sha256Hex(std::string_view bytes) {
    Sha256 h;
    h.update(bytes.data(), bytes.size());
    return toHex(h.finish());
}

}  // namespace swaylab
