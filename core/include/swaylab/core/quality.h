#pragma once
// Data-quality checks. A flag never silently changes a number: it says what was found and what the
// analysis did about it (mask, interpolate, shorten), and is stored with the result.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "swaylab/core/text.h"
#include "swaylab/core/types.h"

namespace swaylab {

enum class Severity { Info, Warning, Error };
const char* toString(Severity);

/// A stretch of a recording [s]: from start_s to end_s on the time axis of its samples, sample i
/// covering i/fs to (i + 1)/fs (the first sample at 0).
struct TimeSpan {
    double start_s = 0, end_s = 0;
};

/// At most this many stretches are kept per flag (the first ones; `count` still counts them all).
inline constexpr std::size_t kMaxFlagSpans = 256;

struct QualityFlag {
    std::string id;  // low_fz, dropout, non_finite, time_nonuniform, time_duplicate, saturation,
                     // too_short, gap_interpolated, segment_analysed, com_edges, imu_tilt, ...
    Severity severity = Severity::Warning;
    std::size_t count = 0;  // samples concerned
    double first_time = 0;  // [s] where it first occurs
    Text text;              // one line for a clinician (coded: core/text.h)
    /// Where the samples concerned are, consecutive ones as one stretch, in time order (at most
    /// kMaxFlagSpans); empty for a flag about the whole trial or the analysis (too short, IMU tilt).
    std::vector<TimeSpan> spans{};
    /// The English line.
    std::string message() const { return text.english(); }
};

/// The stretches of the samples where mask[i] is 1 (a mask of 0s and 1s), sample i at i/fs.
std::vector<TimeSpan> spansOf(const std::vector<std::uint8_t>& mask, double fs);

struct QualityReport {
    std::vector<QualityFlag> flags;
    QualityFlag& add(QualityFlag f) { return flags.emplace_back(std::move(f)); }
    const QualityFlag* find(const std::string& id) const;
    bool has(const std::string& id) const { return find(id) != nullptr; }
};

/// The codes of quality messages and null reasons (core/text.h).
namespace quality_text = text_code;

/// Time stamps: duplicates and intervals deviating more than 10 % from 1/fs.
void checkTimestamps(const Series& time, double fs, QualityReport& q);
/// Rows where every channel is exactly zero (a dropped packet from many amplifiers).
std::vector<std::uint8_t> findDropouts(const std::vector<const Series*>& channels);
/// Non-finite samples in any channel.
std::vector<std::uint8_t> findNonFinite(const std::vector<const Series*>& channels);
/// Saturation: runs of >= minRun samples pinned at a channel's extreme value. The flat top of a
/// smooth peak seen through a coarse resolution is not: flanked on each side by a run one
/// resolution step (the channel's smallest step) lower and at least a tenth of its length. With `mask`
/// (x.size() long), sets mask[i] = 1 for the samples of those runs.
std::size_t countSaturated(const Series& x, std::size_t minRun = 5,
                           std::vector<std::uint8_t>* mask = nullptr);

/// What a device's link recorded in a recording's metadata (devices/serial_protocol.h writes it):
/// counts as decimal integers, the gaps' spans as "P:0.125-0.250;I:3.010-3.020" [s].
namespace link_key {
inline constexpr const char* kLost = "link.lost_samples";
inline constexpr const char* kGaps = "link.gaps";
inline constexpr const char* kGapSpans = "link.gap_spans";
inline constexpr const char* kChecksum = "link.checksum_errors";
inline constexpr const char* kGarbage = "link.garbage_lines";
inline constexpr const char* kLate = "link.late_samples";
inline constexpr const char* kDuplicate = "link.duplicate_samples";
/// Why a recording ended before its time (a silent device, a changed header, a pulled cable).
inline constexpr const char* kEndedEarly = "acquisition.ended_early";
}  // namespace link_key
/// The link's faults as quality flags: link_lost (with the gaps' spans), link_corrupt, link_late,
/// ended_early. Nothing when the metadata has none.
void checkLink(const std::map<std::string, std::string>& metadata, QualityReport& q);

}  // namespace swaylab
