#include "swaylab/core/geometry.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SWAYLAB_GEOMETRY_AVX512 1
#endif

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>

#include "swaylab/core/cpu_features.h"

namespace swaylab::geometry {
namespace {
double cross(const Point& o, const Point& a, const Point& b) {
    return (a.ap - o.ap) * (b.ml - o.ml) - (a.ml - o.ml) * (b.ap - o.ap);
}
double dist2(const Point& a, const Point& b) {
    const double dx = a.ap - b.ap, dy = a.ml - b.ml;
    return dx * dx + dy * dy;
}

std::atomic<bool> g_allowAvx512{true};

#ifdef SWAYLAB_GEOMETRY_AVX512
// The octagon test of diameter() for eight points per instruction: the points outside any of the
// eight half-planes (a·ap + b·ml > c false, NaN included) are appended to `pts` in index order.
// The products and sums are those of the SSE2 loop (no fused multiply-add: this library is built
// with -ffp-contract=off), so both keep exactly the same points. Returns the first index left.
// (The SSE2 loop, one point and two edges at a time, spilled its twelve edge vectors to the stack
// and was ~7 % of an analysis.)
__attribute__((target("avx512f"))) std::size_t outsideOctagonAvx512(const double* ap, const double* ml,
                                                                    std::size_t n, const double* ea,
                                                                    const double* eb, const double* ec,
                                                                    std::vector<Point>& pts) {
    __m512d A[8], B[8], C[8];
    for (int e = 0; e < 8; ++e) {
        A[e] = _mm512_set1_pd(ea[e]);
        B[e] = _mm512_set1_pd(eb[e]);
        C[e] = _mm512_set1_pd(ec[e]);
    }
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        const __m512d x = _mm512_loadu_pd(ap + i), y = _mm512_loadu_pd(ml + i);
        __mmask8 in = 0xFF;
        for (int e = 0; e < 8; ++e)
            in = _mm512_mask_cmp_pd_mask(in, _mm512_add_pd(_mm512_mul_pd(A[e], x), _mm512_mul_pd(B[e], y)),
                                         C[e], _CMP_GT_OQ);
        for (unsigned out = static_cast<unsigned>(static_cast<std::uint8_t>(~in)); out; out &= out - 1) {
            const std::size_t k = i + static_cast<std::size_t>(std::countr_zero(out));
            pts.push_back({ap[k], ml[k]});
        }
    }
    _mm256_zeroupper();  // before the legacy-SSE code after it (cpu_features.h); GCC adds none at -O0
    return i;
}
#endif
}  // namespace

void allowAvx512(bool on) {
    g_allowAvx512.store(on);
}

std::vector<Point> convexHull(std::vector<Point> p) {
    std::sort(p.begin(), p.end(),
              [](const Point& a, const Point& b) { return a.ap < b.ap || (a.ap == b.ap && a.ml < b.ml); });
    p.erase(std::unique(p.begin(), p.end(),
                        [](const Point& a, const Point& b) { return a.ap == b.ap && a.ml == b.ml; }),
            p.end());
    if (p.size() < 3) return p;
    std::vector<Point> h(2 * p.size());
    std::size_t k = 0;
    for (const auto& q : p) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], q) <= 0) --k;
        h[k++] = q;
    }
    for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
        while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
        h[k++] = p[i];
    }
    h.resize(k - 1);
    return h;
}

double diameter(const Series& ap, const Series& ml) {
    const std::size_t n = ap.size();
    if (n == 0) return 0.0;
    // Akl–Toussaint: points strictly inside the octagon of the extreme points (min/max of ap, ml,
    // ap+ml, ap−ml) cannot be on the hull; dropping them first leaves few points to sort.
    // A NaN coordinate has no place in a shape: NaN (the caller reports the measure null).
    // The first index of the largest ap, ap+ml, ml, ml−ap, −ap, −ap−ml, −ml, ap−ml: the eight extreme
    // values first (min and max are exact, so SSE2 lanes find the same values), then one scan for
    // the first index of each, which ends as soon as all eight are found. (Tracking the indices in
    // the same loop as the values took a conditional move or branch per extreme and point.)
    double hx = ap[0], hs = ap[0] + ml[0], hy = ml[0], hd = ml[0] - ap[0];
    double lx = hx, ls = hs, ly = hy, ld = hd;
    std::size_t i0 = 1;
#if defined(__SSE2__)
    if (n >= 9) {
        __m128d Hx = _mm_set1_pd(hx), Hs = _mm_set1_pd(hs), Hy = _mm_set1_pd(hy), Hd = _mm_set1_pd(hd);
        __m128d Lx = Hx, Ls = Hs, Ly = Hy, Ld = Hd, nan = _mm_setzero_pd();
        for (; i0 + 2 <= n; i0 += 2) {
            const __m128d x = _mm_loadu_pd(ap.data() + i0), y = _mm_loadu_pd(ml.data() + i0);
            nan = _mm_or_pd(nan, _mm_cmpunord_pd(x, y));
            const __m128d sum = _mm_add_pd(x, y), dif = _mm_sub_pd(y, x);
            Hx = _mm_max_pd(Hx, x), Lx = _mm_min_pd(Lx, x);
            Hs = _mm_max_pd(Hs, sum), Ls = _mm_min_pd(Ls, sum);
            Hy = _mm_max_pd(Hy, y), Ly = _mm_min_pd(Ly, y);
            Hd = _mm_max_pd(Hd, dif), Ld = _mm_min_pd(Ld, dif);
        }
        auto hmax = [](__m128d v) {
            return std::max(_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)));
        };
        auto hmin = [](__m128d v) {
            return std::min(_mm_cvtsd_f64(v), _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)));
        };
        hx = hmax(Hx), hs = hmax(Hs), hy = hmax(Hy), hd = hmax(Hd);
        lx = hmin(Lx), ls = hmin(Ls), ly = hmin(Ly), ld = hmin(Ld);
        if (_mm_movemask_pd(nan)) return std::nan("");
    }
#endif
    if (std::isnan(ap[0]) || std::isnan(ml[0])) return std::nan("");
    for (std::size_t i = i0; i < n; ++i) {
        const double x = ap[i], y = ml[i], sum = x + y, dif = y - x;
        if (std::isnan(x) || std::isnan(y)) return std::nan("");
        hx = std::max(hx, x), hs = std::max(hs, sum), hy = std::max(hy, y), hd = std::max(hd, dif);
        lx = std::min(lx, x), ls = std::min(ls, sum), ly = std::min(ly, y), ld = std::min(ld, dif);
    }
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    std::size_t ihx = none, ihs = none, ihy = none, ihd = none, ilx = none, ils = none, ily = none,
                ild = none;
    std::size_t left = 8;
    auto scan = [&](std::size_t i) {
        const double x = ap[i], y = ml[i], sum = x + y, dif = y - x;
        auto take = [&](std::size_t& at, bool hit) {
            if (hit && at == none) at = i, --left;
        };
        take(ihx, x == hx), take(ihs, sum == hs), take(ihy, y == hy), take(ihd, dif == hd);
        take(ilx, x == lx), take(ils, sum == ls), take(ily, y == ly), take(ild, dif == ld);
    };
    std::size_t i1 = 0;
#if defined(__SSE2__)
    {  // two points at a time: the scalar check only where one of them is at an extreme
        const __m128d Hx = _mm_set1_pd(hx), Hs = _mm_set1_pd(hs), Hy = _mm_set1_pd(hy), Hd = _mm_set1_pd(hd);
        const __m128d Lx = _mm_set1_pd(lx), Ls = _mm_set1_pd(ls), Ly = _mm_set1_pd(ly), Ld = _mm_set1_pd(ld);
        for (; i1 + 2 <= n && left > 0; i1 += 2) {
            const __m128d x = _mm_loadu_pd(ap.data() + i1), y = _mm_loadu_pd(ml.data() + i1);
            const __m128d sum = _mm_add_pd(x, y), dif = _mm_sub_pd(y, x);
            const __m128d hit = _mm_or_pd(_mm_or_pd(_mm_or_pd(_mm_cmpeq_pd(x, Hx), _mm_cmpeq_pd(x, Lx)),
                                                    _mm_or_pd(_mm_cmpeq_pd(y, Hy), _mm_cmpeq_pd(y, Ly))),
                                          _mm_or_pd(_mm_or_pd(_mm_cmpeq_pd(sum, Hs), _mm_cmpeq_pd(sum, Ls)),
                                                    _mm_or_pd(_mm_cmpeq_pd(dif, Hd), _mm_cmpeq_pd(dif, Ld))));
            if (_mm_movemask_pd(hit)) {
                scan(i1);
                scan(i1 + 1);
            }
        }
    }
#endif
    for (; i1 < n && left > 0; ++i1) scan(i1);
    for (std::size_t at : {ihx, ihs, ihy, ihd, ilx, ils, ily, ild})
        if (at == none) return std::nan("");  // ±∞ − ±∞: no extreme point to be found
    const std::size_t ext[8] = {ihx, ihs, ihy, ihd, ilx, ils, ily, ild};
    std::vector<Point> poly;  // counter-clockwise by construction (directions turn CCW)
    for (int k = 0; k < 8; ++k) {
        const Point q{ap[ext[k]], ml[ext[k]]};
        if (poly.empty() || poly.back().ap != q.ap || poly.back().ml != q.ml) poly.push_back(q);
    }
    while (poly.size() > 1 && poly.front().ap == poly.back().ap && poly.front().ml == poly.back().ml)
        poly.pop_back();
    std::vector<Point> pts;
    pts.reserve(n / 8 + 16);
    // Each octagon edge as a half-plane a·ap + b·ml > c (the same sign as cross(p0, p1, q) > 0), so
    // the test per point is 8 multiply-adds without branches between them.
    // Fewer than 8 edges are padded with half-planes every point is in (0·ap + 0·ml > −1), so the
    // loop has a fixed length the compiler unrolls.
    const std::size_t ne = poly.size() >= 3 ? poly.size() : 0;
    double ea[8] = {}, eb[8] = {}, ec[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
    for (std::size_t e = 0; e < ne; ++e) {
        const Point& p0 = poly[e];
        const Point& p1 = poly[e + 1 == ne ? 0 : e + 1];
        ea[e] = -(p1.ml - p0.ml);
        eb[e] = p1.ap - p0.ap;
        ec[e] = ea[e] * p0.ap + eb[e] * p0.ml;
    }
#if defined(__SSE2__)
    // Two edges per instruction (every x86-64 CPU has SSE2): the same products and sums.
    __m128d A[4], B[4], C[4];
    for (int e = 0; e < 4; ++e) {
        A[e] = _mm_loadu_pd(ea + 2 * e);
        B[e] = _mm_loadu_pd(eb + 2 * e);
        C[e] = _mm_loadu_pd(ec + 2 * e);
    }
    std::size_t i0v = 0;
#ifdef SWAYLAB_GEOMETRY_AVX512
    static const bool avx512 = cpu::hasAvx512();
    if (ne > 0 && avx512 && g_allowAvx512.load(std::memory_order_relaxed))
        i0v = outsideOctagonAvx512(ap.data(), ml.data(), n, ea, eb, ec, pts);
#endif
    for (std::size_t i = i0v; i < n; ++i) {
        const __m128d x = _mm_set1_pd(ap[i]), y = _mm_set1_pd(ml[i]);
        __m128d in = _mm_cmpgt_pd(_mm_add_pd(_mm_mul_pd(A[0], x), _mm_mul_pd(B[0], y)), C[0]);
#pragma GCC unroll 4
        for (int e = 1; e < 4; ++e)
            in = _mm_and_pd(in, _mm_cmpgt_pd(_mm_add_pd(_mm_mul_pd(A[e], x), _mm_mul_pd(B[e], y)), C[e]));
        if (!(ne > 0 && _mm_movemask_pd(in) == 3)) pts.push_back({ap[i], ml[i]});
    }
#else
    for (std::size_t i = 0; i < n; ++i) {
        const double x = ap[i], y = ml[i];
        bool inside = ne > 0;
        for (std::size_t e = 0; e < 8; ++e) inside &= ea[e] * x + eb[e] * y > ec[e];
        if (!inside) pts.push_back({x, y});
    }
#endif
    const auto h = convexHull(std::move(pts));
    const std::size_t m = h.size();
    if (m == 0) return 0.0;
    if (m == 1) return 0.0;
    if (m == 2) return std::sqrt(dist2(h[0], h[1]));
    double best = 0.0;
    std::size_t j = 1;
    for (std::size_t i = 0; i < m; ++i) {
        const std::size_t ni = (i + 1) % m;
        // Advance j while the triangle area (distance from edge i→ni) grows.
        while (std::abs(cross(h[i], h[ni], h[(j + 1) % m])) > std::abs(cross(h[i], h[ni], h[j])))
            j = (j + 1) % m;
        best = std::max({best, dist2(h[i], h[j]), dist2(h[ni], h[j])});
    }
    return std::sqrt(best);
}

}  // namespace swaylab::geometry
