// IMU recordings in the APDM-style HDF5 layout, and the "h5" entry of the reader registry.
#include "swaylab/storage/trial_file.h"

#include <Eigen/Dense>
#include <array>
#include <cctype>
#include <cmath>

#include "hdf5_common.h"
#include "swaylab/devices/clock.h"
#include "swaylab/devices/imu_axes.h"
#include "swaylab/devices/reader.h"

namespace swaylab {

namespace {
Recording readImu(hid_t file, const std::string& path, const std::string& axesSpec,
                  const std::string& sensorWanted) {
    const ImuAxisMap axes = parseImuAxes(path, axesSpec);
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
    for (std::size_t i = 0; i < n; ++i)
        appendMapped(m, axes, &acc[i * 3], gyr.empty() ? nullptr : &gyr[i * 3]);
    Recording r;
    r.imu = std::move(m);
    r.metadata["source.format"] = "imu-hdf5 (APDM layout)";
    r.metadata["source.file"] = path;
    r.metadata["imu.sensor"] = id;
    r.metadata["imu.axes"] = axesSpec;
    // APDM's Time is µs since the Unix epoch (UTC): the clock for aligning with a plate (clock.h).
    if (looksUnixTime(time.front() * 1e-6)) setClockEpoch(r, time.front() * 1e-6);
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
             return apdm ? readImuHdf5(path, opt.imu_axes.empty() ? "+x,+y,-z" : opt.imu_axes, opt.imu_sensor)
                         : readTrialFile(path).recording;
         }});
}

}  // namespace swaylab
