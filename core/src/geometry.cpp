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
    std::sort(p.begin(), p.end(), [](const Point& a, const Point& b) {
        return a.ap < b.ap || (a.ap == b.ap && a.ml < b.ml);
    });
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
    std::vector<Point> pts(ap.size());
    for (std::size_t i = 0; i < ap.size(); ++i) pts[i] = {ap[i], ml[i]};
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
