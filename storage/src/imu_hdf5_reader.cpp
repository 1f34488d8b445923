// IMU recordings in the APDM-style HDF5 layout, and the "h5" entry of the reader registry.
#include "swaylab/storage/trial_file.h"

#include <Eigen/Dense>
#include <array>
#include <cctype>
#include <cmath>

#include "hdf5_common.h"
#include "swaylab/devices/reader.h"

namespace swaylab {

namespace {

// Parses "+x,-y,+z" into (index, sign) for ap, ml, v.
std::array<std::pair<int, double>, 3> parseAxes(const std::string& path, const std::string& spec) {
    std::array<std::pair<int, double>, 3> out{};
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
        throw ReadError(path, "--imu-axes", "expected three axes AP,ML,V such as +x,+y,+z");
    for (int k = 0; k < 3; ++k) {
        std::string p = parts[static_cast<std::size_t>(k)];
        double sign = 1;
        if (!p.empty() && (p[0] == '+' || p[0] == '-')) {
            sign = p[0] == '-' ? -1 : 1;
            p = p.substr(1);
        }
        if (p.size() != 1 || p[0] < 'x' || p[0] > 'z' || used[p[0] - 'x'])
            throw ReadError(path, "--imu-axes",
                            "expected each of x, y, z once with an optional sign, got '" + spec + "'");
        used[p[0] - 'x'] = true;
        out[static_cast<std::size_t>(k)] = {p[0] - 'x', sign};
    }
    // Sensor frames are right-handed, and so is (ap, v, ml): a mapping that is not would flip the
    // sign of the angular velocity.
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    const int order[3] = {0, 2, 1};  // rows ap, v, ml
    for (int r = 0; r < 3; ++r)
        m(r, out[static_cast<std::size_t>(order[r])].first) = out[static_cast<std::size_t>(order[r])].second;
    if (m.determinant() < 0)
        throw ReadError(path, "--imu-axes",
                        "'" + spec +
                            "' is a left-handed mapping: flip the sign of one axis (x forward, y right, z "
                            "down is +x,+y,-z)");
    return out;
}

}  // namespace

namespace {
Recording readImu(hid_t file, const std::string& path, const std::string& axesSpec,
                  const std::string& sensorWanted) {
    const auto axes = parseAxes(path, axesSpec);
    if (H5Lexists(file, "/Sensors", H5P_DEFAULT) <= 0)
        throw ReadError(path, "/Sensors",
                        "missing group: expected /Sensors/<id>/{Accelerometer,Gyroscope,Time}");
    h5::Handle sensors(H5Gopen2(file, "/Sensors", H5P_DEFAULT), H5Gclose);
    hsize_t count = 0;
    H5Gget_num_objs(sensors, &count);
    if (count == 0) throw ReadError(path, "/Sensors", "no sensor in the file");
    std::string id = sensorWanted;
    if (id.empty()) {
        char name[256];
        H5Gget_objname_by_idx(sensors, 0, name, sizeof name);
        id = name;
    }
    const std::string g = "/Sensors/" + id;
    if (H5Lexists(file, g.c_str(), H5P_DEFAULT) <= 0) throw ReadError(path, g, "no such sensor");
    auto matrix = [&](const std::string& ds, bool required) -> std::vector<double> {
        const std::string p = g + "/" + ds;
        if (H5Lexists(file, p.c_str(), H5P_DEFAULT) <= 0) {
            if (required) throw ReadError(path, p, "missing dataset: expected N×3 float64");
            return {};
        }
        h5::Handle d(H5Dopen2(file, p.c_str(), H5P_DEFAULT), H5Dclose);
        h5::Handle space(H5Dget_space(d), H5Sclose);
        hsize_t dims[2] = {0, 0};
        const int nd = H5Sget_simple_extent_ndims(space);
        H5Sget_simple_extent_dims(space, dims, nullptr);
        const hsize_t cols = nd == 1 ? 1 : dims[1];
        if (nd < 1 || nd > 2 || (ds != "Time" && cols != 3))
            throw ReadError(path, p,
                            "expected an N×3 dataset, found " + std::to_string(nd) + " dimension(s)");
        if (dims[0] > (hsize_t{1} << 31)) throw ReadError(path, p, "absurd length");
        std::vector<double> v(dims[0] * cols);
        if (!v.empty() && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
            throw ReadError(path, p, "cannot read (corrupt or not numeric)");
        return v;
    };
    const auto acc = matrix("Accelerometer", true);
    const auto gyr = matrix("Gyroscope", false);
    const auto time = matrix("Time", false);
    const std::size_t n = acc.size() / 3;
    if (n < 2) throw ReadError(path, g + "/Accelerometer", "fewer than 2 samples");
    if (!gyr.empty() && gyr.size() != acc.size())
        throw ReadError(path, g + "/Gyroscope", "length differs from the accelerometer");
    ImuData m;
    if (time.size() == n) {
        std::vector<double> d;
        for (std::size_t i = 1; i < n; ++i) d.push_back(time[i] - time[i - 1]);
        std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
        const double med = d[d.size() / 2] * 1e-6;  // µs
        if (!(med > 0)) throw ReadError(path, g + "/Time", "time stamps do not increase");
        m.fs = std::round(1.0 / med * 1000.0) / 1000.0;
        for (std::size_t i = 0; i < n; ++i) m.time.push_back((time[i] - time[0]) * 1e-6);
    } else {
        throw ReadError(path, g + "/Time",
                        "missing or wrong-length Time dataset (µs), needed for the sample rate");
    }
    auto comp = [&](const std::vector<double>& v, std::size_t i, int k) {
        return axes[static_cast<std::size_t>(k)].second *
               v[i * 3 + static_cast<std::size_t>(axes[static_cast<std::size_t>(k)].first)];
    };
    for (std::size_t i = 0; i < n; ++i) {
        m.acc_ap.push_back(comp(acc, i, 0));
        m.acc_ml.push_back(comp(acc, i, 1));
        m.acc_v.push_back(comp(acc, i, 2));
        if (!gyr.empty()) {
            // ω in (ap, v, ml): the rate of the ap sway angle is −ω_ml, of the ml angle +ω_ap.
            m.gyro_ap.push_back(-comp(gyr, i, 1));
            m.gyro_ml.push_back(comp(gyr, i, 0));
            m.gyro_v.push_back(comp(gyr, i, 2));
        }
    }
    Recording r;
    r.imu = std::move(m);
    r.metadata["source.format"] = "imu-hdf5 (APDM layout)";
    r.metadata["source.file"] = path;
    r.metadata["imu.sensor"] = id;
    r.metadata["imu.axes"] = axesSpec;
    return r;
}
}  // namespace

Recording readImuHdf5(const std::string& path, const std::string& axesSpec, const std::string& sensorWanted) {
    const std::lock_guard<std::recursive_mutex> lock(h5::lock());
    h5::quiet();
    // A foreign file: parsed in a child process first (h5::SafeFile).
    const h5::SafeFile file(path, kMaxTrialFileBytes,
                            [&](hid_t f) { (void)readImu(f, path, axesSpec, sensorWanted); });
    return readImu(file.id(), path, axesSpec, sensorWanted);
}

void registerStorageReaders() {
    registerReader(
        {"h5", "HDF5: SwayLab trial file, or an IMU recording in the APDM layout",
         [](const std::string&, const std::string& head) { return looksHdf5(head); },
         [](const std::string& path, const ReadOptions& opt) {
             const std::lock_guard<std::recursive_mutex> lock(h5::lock());
             h5::quiet();
             auto isApdm = [](hid_t f) {
                 return H5Lexists(f, "/Sensors", H5P_DEFAULT) > 0 && H5Aexists(f, "schema") <= 0;
             };
             bool apdm = false;
             {
                 const h5::SafeFile f(path, kMaxTrialFileBytes, [&](hid_t id) { (void)isApdm(id); });
                 apdm = isApdm(f.id());
             }
             return apdm ? readImuHdf5(path, opt.imu_axes, opt.imu_sensor) : readTrialFile(path).recording;
         }});
}

}  // namespace swaylab
