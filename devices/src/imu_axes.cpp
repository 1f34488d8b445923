#include "swaylab/devices/imu_axes.h"

#include <Eigen/Dense>
#include <cctype>
#include <vector>

#include "swaylab/devices/reader.h"

namespace swaylab {

ImuAxisMap parseImuAxes(const std::string& file, const std::string& spec) {
    ImuAxisMap out;
    out.spec = spec;
    std::vector<std::string> parts;
    std::string cur;
    for (char c : spec + ",") {
        if (c == ',') {
            parts.push_back(cur);
            cur.clear();
        } else if (c != ' ') {
            cur.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
        }
    }
    bool used[3] = {false, false, false};
    if (parts.size() != 3)
        throw ReadError(file, "--imu-axes", "expected three axes AP,ML,V such as +x,+y,+z");
    for (std::size_t k = 0; k < 3; ++k) {
        std::string p = parts[k];
        double sign = 1;
        if (!p.empty() && (p[0] == '+' || p[0] == '-')) {
            sign = p[0] == '-' ? -1 : 1;
            p = p.substr(1);
        }
        if (p.size() != 1 || p[0] < 'x' || p[0] > 'z' || used[p[0] - 'x'])
            throw ReadError(file, "--imu-axes",
                            "expected each of x, y, z once with an optional sign, got '" + spec + "'");
        used[p[0] - 'x'] = true;
        out.axes[k] = {p[0] - 'x', sign};
    }
    // (ap, v, ml) is right-handed, as the sensor frame is: the mapping must be a rotation.
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    const std::size_t order[3] = {0, 2, 1};  // rows ap, v, ml
    for (int r = 0; r < 3; ++r) m(r, out.axes[order[r]].first) = out.axes[order[r]].second;
    if (m.determinant() < 0)
        throw ReadError(file, "--imu-axes",
                        "'" + spec +
                            "' is a left-handed mapping: flip the sign of one axis (x forward, y right, z "
                            "down is +x,+y,-z)");
    return out;
}

std::string phoneAxesFor(const std::string& file, const std::string& placement) {
    if (placement.empty() || placement == "lower-back") return "-z,+x,+y";
    if (placement == "sternum") return "+z,-x,+y";
    throw ReadError(file, "--imu-placement", "expected lower-back or sternum, got '" + placement + "'");
}

void appendMapped(ImuData& imu, const ImuAxisMap& map, const double acc[3], const double* gyro) {
    auto comp = [&](const double* v, std::size_t k) {
        return map.axes[k].second * v[static_cast<std::size_t>(map.axes[k].first)];
    };
    imu.acc_ap.push_back(comp(acc, 0));
    imu.acc_ml.push_back(comp(acc, 1));
    imu.acc_v.push_back(comp(acc, 2));
    if (gyro) {
        imu.gyro_ap.push_back(-comp(gyro, 1));
        imu.gyro_ml.push_back(comp(gyro, 0));
        imu.gyro_v.push_back(comp(gyro, 2));
    }
}

}  // namespace swaylab
