#include "swaylab/devices/clock.h"

#include <cmath>
#include <cstdio>

#include "swaylab/devices/reader.h"
#include "text_layouts.h"

namespace swaylab {

namespace {
std::string seconds(double s, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, s);
    return buf;
}
}  // namespace

std::optional<double> clockEpoch(const Recording& r) {
    const auto it = r.metadata.find(kClockEpochKey);
    if (it == r.metadata.end()) return std::nullopt;
    const auto v = text::parseNumber(it->second);
    if (!v || !looksUnixTime(*v)) return std::nullopt;
    return v;
}

void setClockEpoch(Recording& r, double unixSeconds) {
    r.metadata[kClockEpochKey] = seconds(unixSeconds, 6);
}

ImuPlacement attachImu(Recording& plate, Recording imuRec, const std::string& plateName,
                       const std::string& imuName, std::optional<double> offset_s) {
    if (!imuRec.imu || imuRec.imu->size() == 0)
        throw ReadError(imuName, "", "no IMU channels (expected acc_ap, acc_ml, acc_v)");
    ImuData& m = *imuRec.imu;
    if (!(m.fs > 0)) throw ReadError(imuName, "", "the IMU has no sample rate");
    if (m.time.size() != m.size()) {
        m.time.resize(m.size());
        for (std::size_t j = 0; j < m.size(); ++j) m.time[j] = static_cast<double>(j) / m.fs;
    }
    if (plate.time.empty() && plate.fs > 0)
        for (std::size_t i = 0; i < plate.samples(); ++i)
            plate.time.push_back(static_cast<double>(i) / plate.fs);
    const double p0 = plate.time.empty() ? 0.0 : plate.time.front();
    const double p1 = plate.time.empty() ? 0.0 : plate.time.back();
    ImuPlacement out;
    double shift;  // added to the IMU's stamps to put them on the plate's clock
    const auto ep = clockEpoch(plate), ei = clockEpoch(imuRec);
    if (offset_s) {
        shift = p0 + *offset_s - m.time.front();
        out.how = "given offset (--imu-offset)";
    } else if (ep && ei) {
        shift = *ei - *ep;
        out.how = "time stamps on one clock (Unix time of both sources)";
    } else {
        shift = p0 - m.time.front();
        out.how = std::string("by first samples: ") + (ep   ? "the IMU gives no absolute clock"
                                                       : ei ? "the plate gives no absolute clock"
                                                            : "neither recording gives an absolute clock");
    }
    for (double& t : m.time) t += shift;
    out.offset_s = m.time.front() - p0;
    if (!plate.time.empty() && (m.time.back() < p0 || m.time.front() > p1))
        throw ReadError(imuName, "",
                        "its samples (" + seconds(m.time.front() - p0, 3) + " s to " +
                            seconds(m.time.back() - p0, 3) + " s from the plate's start, by " + out.how +
                            ") do not overlap the plate recording " + plateName + " (0 s to " +
                            seconds(p1 - p0, 3) + " s)");
    for (const auto& [k, v] : imuRec.metadata)
        if (k.rfind("imu.", 0) == 0) plate.metadata[k] = v;
    if (const auto f = imuRec.metadata.find("source.file"); f != imuRec.metadata.end())
        plate.metadata["imu.source.file"] = f->second;
    else
        plate.metadata["imu.source.file"] = imuName;
    if (const auto f = imuRec.metadata.find("source.format"); f != imuRec.metadata.end())
        plate.metadata["imu.source.format"] = f->second;
    plate.metadata["imu.alignment"] = out.how;
    plate.metadata["imu.offset_s"] = seconds(out.offset_s, 6);
    if (!imuRec.truth_theta_ap.empty()) {
        plate.truth_theta_ap = std::move(imuRec.truth_theta_ap);
        plate.truth_theta_ml = std::move(imuRec.truth_theta_ml);
    }
    plate.imu = std::move(m);
    return out;
}

}  // namespace swaylab
