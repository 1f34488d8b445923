#pragma once
// Planar geometry for sway paths: convex hull and diameter in O(n log n).
#include <utility>
#include <vector>

#include "swaylab/core/types.h"

namespace swaylab::geometry {

struct Point {
    double ap, ml;
};

/// Andrew's monotone chain; counter-clockwise, no collinear points.
std::vector<Point> convexHull(std::vector<Point> pts);
/// The largest distance between any two points (resultant range), by rotating calipers on the hull.
double diameter(const Series& ap, const Series& ml);

}  // namespace swaylab::geometry
