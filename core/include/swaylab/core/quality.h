#pragma once
// Data-quality checks. A flag never silently changes a number: it says what was found and what the
// analysis did about it (mask, interpolate, shorten), and is stored with the result.
#include <cstdint>
#include <string>
#include <vector>

#include "swaylab/core/types.h"

namespace swaylab {

enum class Severity { Info, Warning, Error };
const char* toString(Severity);

struct QualityFlag {
    std::string id;  // low_fz, dropout, non_finite, time_nonuniform, time_duplicate, saturation,
                     // too_short, gap_interpolated, segment_analysed, com_edges, imu_tilt, ...
    Severity severity = Severity::Warning;
    std::size_t count = 0;  // samples concerned
    double first_time = 0;  // [s] where it first occurs
    std::string message;    // one line for a clinician
};

struct QualityReport {
    std::vector<QualityFlag> flags;
    void add(QualityFlag f) { flags.push_back(std::move(f)); }
    const QualityFlag* find(const std::string& id) const;
    bool has(const std::string& id) const { return find(id) != nullptr; }
};

/// Time stamps: duplicates and intervals deviating more than 10 % from 1/fs.
void checkTimestamps(const Series& time, double fs, QualityReport& q);
/// Rows where every channel is exactly zero (a dropped packet from many amplifiers).
std::vector<std::uint8_t> findDropouts(const std::vector<const Series*>& channels);
/// Non-finite samples in any channel.
std::vector<std::uint8_t> findNonFinite(const std::vector<const Series*>& channels);
/// Saturation: runs of >= minRun samples pinned at a channel's extreme value.
std::size_t countSaturated(const Series& x, std::size_t minRun = 5);

}  // namespace swaylab
