#include "swaylab/core/geometry.h"

#include <algorithm>
#include <cmath>

namespace swaylab::geometry {
namespace {
double cross(const Point& o, const Point& a, const Point& b) {
    return (a.ap - o.ap) * (b.ml - o.ml) - (a.ml - o.ml) * (b.ap - o.ap);
}
double dist2(const Point& a, const Point& b) {
    const double dx = a.ap - b.ap, dy = a.ml - b.ml;
    return dx * dx + dy * dy;
}
}  // namespace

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
    // A non-finite coordinate has no place in a shape: NaN (the caller reports the measure null).
    for (std::size_t i = 0; i < n; ++i)
        if (!std::isfinite(ap[i]) || !std::isfinite(ml[i])) return std::nan("");
    // Akl & Toussaint (1978): the points of largest ap, ap+ml, ml, ml−ap, −ap, −ap−ml, −ml and ap−ml
    // (the first of each) span an octagon; points strictly inside it cannot be on the hull, so
    // dropping them first leaves few points to sort.
    auto keys = [&](std::size_t i, double(&k)[8]) {
        const double x = ap[i], y = ml[i];
        k[0] = x, k[1] = x + y, k[2] = y, k[3] = y - x;
        k[4] = -x, k[5] = -(x + y), k[6] = -y, k[7] = -(y - x);
    };
    std::size_t ext[8] = {};
    double top[8], k[8];
    keys(0, top);
    for (std::size_t i = 1; i < n; ++i) {
        keys(i, k);
        for (int e = 0; e < 8; ++e)
            if (k[e] > top[e]) top[e] = k[e], ext[e] = i;
    }
    std::vector<Point> poly;  // counter-clockwise: the eight directions turn counter-clockwise
    for (std::size_t e : ext) {
        const Point q{ap[e], ml[e]};
        if (poly.empty() || poly.back().ap != q.ap || poly.back().ml != q.ml) poly.push_back(q);
    }
    while (poly.size() > 1 && poly.front().ap == poly.back().ap && poly.front().ml == poly.back().ml)
        poly.pop_back();
    std::vector<Point> pts;
    if (poly.size() < 3) {
        for (std::size_t i = 0; i < n; ++i) pts.push_back({ap[i], ml[i]});
    } else {
        for (std::size_t i = 0; i < n; ++i) {
            const Point q{ap[i], ml[i]};
            bool inside = true;
            for (std::size_t e = 0; e < poly.size() && inside; ++e)
                inside = cross(poly[e], poly[(e + 1) % poly.size()], q) > 0;
            if (!inside) pts.push_back(q);
        }
    }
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
