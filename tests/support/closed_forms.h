#pragma once
// Closed forms the tests use as independent oracles (no core code).
#include <cmath>

namespace closed_form {

/// F(0.95; 2, m): the F(2, m) CDF is 1 − (1 + 2x/m)^(−m/2), so the quantile is (m/2)·(0.05^(−2/m) − 1).
inline double f95TwoDf(double m) {
    return m / 2 * (std::pow(0.05, -2 / m) - 1);
}

}  // namespace closed_form
