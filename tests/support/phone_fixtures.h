#pragma once
// Smartphone IMU exports written from a simulated trunk IMU, in the layouts phyphox and Sensor Logger
// write (see devices/src/phone_reader.cpp for the sources): the body-frame specific force and rates
// of the simulator are put into the phone's frame for a placement, sampled at jittered, irregular
// times (each sensor on its own clock) and written with the export's separators, decimal mark,
// header names and units.
#include <zip.h>

#include <QDir>
#include <QFile>
#include <QString>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "swaylab/core/types.h"
#include "swaylab/devices/imu_axes.h"

namespace phone_fixture {

struct Sample {
    double t;
    std::array<double, 3> acc, gyro;  // phone axes x, y, z: m/s² (specific force), rad/s
};

// The IMU of `rec` (body axes) in the phone's axes of `spec` ("-z,+x,+y" for the lower back),
// sampled at nominal `fs` with each stamp jittered by up to ±`jitter` s and a start `offset` s late,
// by linear interpolation of the simulator's (faster) samples.
inline std::vector<Sample> phoneSamples(const swaylab::Recording& rec, const std::string& spec, double fs,
                                        double jitter, double offset, unsigned seed) {
    const swaylab::ImuAxisMap map = swaylab::parseImuAxes("fixture", spec);
    const swaylab::ImuData& m = *rec.imu;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::vector<Sample> out;
    const double end = static_cast<double>(m.size() - 1) / m.fs;
    for (std::size_t j = 0;; ++j) {
        const double t = offset + static_cast<double>(j) / fs + u(rng);
        if (t >= end) break;
        if (t < 0) continue;
        const double x = t * m.fs;
        const auto i = static_cast<std::size_t>(x);
        const double w = x - static_cast<double>(i);
        auto at = [&](const swaylab::Series& s) { return s[i] + w * (s[i + 1] - s[i]); };
        // Body vectors: specific force (ap, ml, v); angular rate about (ap, ml, v) from the named
        // sway rates (gyro_ap = −ω_ml, gyro_ml = ω_ap).
        const double body[3] = {at(m.acc_ap), at(m.acc_ml), at(m.acc_v)};
        const double rate[3] = {at(m.gyro_ml), -at(m.gyro_ap), at(m.gyro_v)};
        Sample s{t, {}, {}};
        for (std::size_t k = 0; k < 3; ++k) {
            const auto [axis, sign] = map.axes[k];
            s.acc[static_cast<std::size_t>(axis)] = sign * body[k];
            s.gyro[static_cast<std::size_t>(axis)] = sign * rate[k];
        }
        out.push_back(s);
    }
    return out;
}

struct Style {
    char sep = ',';
    bool decimalComma = false;
    QString time = "Time (s)";
    QString acc = "Acceleration %1 (m/s^2)";  // %1: x, y or z
    QString gyro = "Gyroscope %1 (rad/s)";
    bool degPerSecond = false;  // the gyroscope in deg/s (the header's unit must say so)
};

// phyphox's number format: "0.000000000E0" with the chosen decimal mark.
inline QString phyphoxNumber(double v, bool decimalComma) {
    QString s = QString::number(v, 'E', 9).replace("E+", "E").replace("E0", "E").replace("E-0", "E-");
    if (s.endsWith("E")) s += "0";
    if (decimalComma) s.replace('.', ',');
    return s;
}

inline QByteArray phyphoxCsv(const std::vector<Sample>& ss, const Style& st, bool gyro) {
    const QString q = "\"";
    QString out = q + st.time + q;
    for (const char* a : {"x", "y", "z"}) out += st.sep + q + (gyro ? st.gyro : st.acc).arg(a) + q;
    out += "\n";
    const double f = gyro && st.degPerSecond ? 180.0 / std::acos(-1.0) : 1.0;
    for (const Sample& s : ss) {
        out += phyphoxNumber(s.t, st.decimalComma);
        for (double v : gyro ? s.gyro : s.acc) out += st.sep + phyphoxNumber(v * f, st.decimalComma);
        out += "\n";
    }
    return out.toUtf8();
}

// Sensor Logger: time (ns since the epoch), seconds_elapsed, then z, y, x.
inline QByteArray sensorLoggerCsv(const std::vector<Sample>& ss, std::int64_t epochNs,
                                  const std::array<double, 3>* subtract, bool gyro, double sign) {
    QByteArray out = "time,seconds_elapsed,z,y,x\n";
    for (const Sample& s : ss) {
        std::array<double, 3> v = gyro ? s.gyro : s.acc;
        for (std::size_t k = 0; k < 3; ++k) v[k] = sign * (v[k] - (subtract ? (*subtract)[k] : 0.0));
        out += QByteArray::number(static_cast<qint64>(epochNs + std::llround(s.t * 1e9))) + "," +
               QByteArray::number(s.t, 'g', 17) + "," + QByteArray::number(v[2], 'g', 17) + "," +
               QByteArray::number(v[1], 'g', 17) + "," + QByteArray::number(v[0], 'g', 17) + "\n";
    }
    return out;
}

inline bool writeFile(const QString& path, const QByteArray& bytes) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

// A zip of name → contents (deflated), as the apps share them.
inline bool writeZip(const QString& path, const std::vector<std::pair<std::string, QByteArray>>& entries) {
    int err = 0;
    zip_t* z = zip_open(QFile::encodeName(path).constData(), ZIP_CREATE | ZIP_TRUNCATE, &err);
    if (!z) return false;
    for (const auto& [name, bytes] : entries) {
        void* copy = std::malloc(static_cast<std::size_t>(bytes.size()));
        std::memcpy(copy, bytes.constData(), static_cast<std::size_t>(bytes.size()));
        zip_source_t* src = zip_source_buffer(z, copy, static_cast<zip_uint64_t>(bytes.size()), 1);
        if (!src || zip_file_add(z, name.c_str(), src, ZIP_FL_OVERWRITE) < 0) {
            zip_discard(z);
            return false;
        }
    }
    return zip_close(z) == 0;
}

// The export as the user has it: `form` "zip" writes base.zip, else the folder base; returns the
// path written, or an empty string on failure.
inline QString writeExport(const QString& base,
                           const std::vector<std::pair<std::string, QByteArray>>& entries,
                           const QString& form) {
    if (form == "zip") return writeZip(base + ".zip", entries) ? base + ".zip" : QString();
    for (const auto& [name, bytes] : entries)
        if (!writeFile(base + "/" + QString::fromStdString(name), bytes)) return {};
    return base;
}

}  // namespace phone_fixture
