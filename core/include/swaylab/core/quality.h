#pragma once
// Data-quality checks. A flag never silently changes a number: it says what was found and what the
// analysis did about it (mask, interpolate, shorten), and is stored with the result.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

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
    std::string message;    // one line for a clinician
    /// Where the samples concerned are, consecutive ones as one stretch, in time order (at most
    /// kMaxFlagSpans); empty for a flag about the whole trial or the analysis (too short, IMU tilt).
    std::vector<TimeSpan> spans{};
};

/// The stretches of the samples where mask[i] is 1 (a mask of 0s and 1s), sample i at i/fs.
std::vector<TimeSpan> spansOf(const std::vector<std::uint8_t>& mask, double fs);

struct QualityReport {
    std::vector<QualityFlag> flags;
    QualityFlag& add(QualityFlag f) { return flags.emplace_back(std::move(f)); }
    const QualityFlag* find(const std::string& id) const;
    bool has(const std::string& id) const { return find(id) != nullptr; }
};

/// The English texts of the quality messages (and of the null reasons made from them), with %1, %2,
/// … where numbers or words go, in order. Every message is made from one of them by
/// qualityMessage(), so that the GUI can give it in the user's language (it finds the text a
/// message was made from and translates that).
namespace quality_text {
inline constexpr const char* kNoSamples = "no samples";
inline constexpr const char* kNoSampleRate = "no sample rate";
inline constexpr const char* kChannelsDiffer = "channels differ in length";
inline constexpr const char* kNonFinite = "%1 sample(s) with NaN or infinite values (masked)";
inline constexpr const char* kDropout =
    "%1 row(s) where every channel is exactly zero (dropped packets, masked)";
inline constexpr const char* kSaturation =
    "%1 sample(s) pinned at a channel's extreme value (amplifier saturation?)";
inline constexpr const char* kLowFz =
    "%1 sample(s) with vertical force below %2 N (off the plate or stepping; COP masked)";
inline constexpr const char* kGapInterpolated = "%1 masked sample(s) in gaps <= %2 s linearly interpolated";
inline constexpr const char* kNoValidSample = "no valid sample";
inline constexpr const char* kSegment = "analysis restricted to the longest valid stretch %1–%2 s";
inline constexpr const char* kNothingAfterTrim = "nothing left after trimming";
inline constexpr const char* kShortAnalysed = "analysed part lasts %1 s: some measures are null";
inline constexpr const char* kLowpassAboveRate = "--lowpass %1 Hz must be below 0.45·fs = %2 Hz";
inline constexpr const char* kImuTilt = "IMU mounting tilt corrected: %1° forward, %2° right";
inline constexpr const char* kImuInvalid = "IMU not analysed: %1";
inline constexpr const char* kForceOffset =
    "horizontal force offset removed before the force-based COM estimates: %1 N ap, %2 N ml (the mean "
    "reaction force over the analysed part)";
inline constexpr const char* kComEdges = "%1 COM sample(s) at the edges are less reliable (%2)";
inline constexpr const char* kComImplausible =
    "COM %1 implausible: its %2 range %3 mm is more than twice the COP's (%4 mm); the integrated "
    "horizontal force drifted";
inline constexpr const char* kComImplausibleNoOffset =
    "COM %1 implausible: its %2 range %3 mm is more than twice the COP's (%4 mm); the integrated "
    "horizontal force drifted (--force-offset mean removes an offset)";
inline constexpr const char* kTimeDuplicate =
    "%1 duplicate or backward time stamp(s); samples taken as uniform at the nominal rate";
inline constexpr const char* kTimeNonuniform =
    "%1 sampling interval(s) off the nominal 1/fs by more than 10 %";
// Reasons of null measures.
inline constexpr const char* kNoPlateData = "no force-plate or COP data in this recording";
inline constexpr const char* kNoValidSampleLong =
    "no valid sample (no load on the plate, or all values invalid)";
inline constexpr const char* kTooShortForTrim = "trial too short for --trim %1 s";
inline constexpr const char* kTooShort = "trial too short";
inline constexpr const char* kTooShortTimeDomain = "trial too short: %1 s < %2 s";
inline constexpr const char* kTooShortSpectrum = "trial too short for a spectrum: %1 s < %2 s";
inline constexpr const char* kTooShortDiffusion = "trial too short for diffusion analysis: %1 s < %2 s";
inline constexpr const char* kTooShortImu = "IMU trial too short: %1 s";
inline constexpr const char* kNoHeight = "body height unknown: give --height-cm";
inline constexpr const char* kComNeedsImu = "COM method %1 needs an IMU";
inline constexpr const char* kComNeedsForces = "COM method %1 needs horizontal forces and body mass";
inline constexpr const char* kNotFinite = "not finite";
inline constexpr const char* kZeroMeanDistance = "zero mean distance (constant signal)";
inline constexpr const char* kDegeneratePath = "degenerate path (constant signal)";
inline constexpr const char* kConstantNoSpectrum = "constant signal: no spectrum";
inline constexpr const char* kNoPowerInBand = "no power in the band (constant signal)";
inline constexpr const char* kNoSpectrum = "no spectrum";
inline constexpr const char* kNonFiniteCom = "non-finite COM";
inline constexpr const char* kDegenerateDiffusion =
    "degenerate diffusion plot (constant signal or too few lags)";
inline constexpr const char* kLosNoCue = "no cue for this direction";
inline constexpr const char* kLosTooShort = "recording too short or without a sample rate";
inline constexpr const char* kLosCueOutside = "cue outside the recording";
inline constexpr const char* kLosNoMovement = "no movement toward the target within the window";
inline constexpr const char* kLosNotApproaching = "the first movement did not approach the target";
// The anthropometry and IMU models' refusals (their exceptions' texts, in null reasons and flags).
inline constexpr const char* kImuTooFew = "IMU: too few samples or no sample rate";
inline constexpr const char* kImuAccLengths = "IMU: accelerometer channels differ in length";
inline constexpr const char* kImuGyroLengths = "IMU: gyroscope channels differ in length";
inline constexpr const char* kImuSensorHeight = "IMU: sensor height must be > 0.1 m";
inline constexpr const char* kImuNotGravity =
    "IMU: mean acceleration %1 m/s² is far from gravity (sensor not static, or not in m/s²)";
inline constexpr const char* kHeightOutOfRange = "height %1 m is outside 0.5–2.5 m";
inline constexpr const char* kMassOutOfRange = "mass %1 kg is outside 10–300 kg";
}  // namespace quality_text

/// Every text of quality_text, for the GUI's tests (each must have a translation).
const std::vector<const char*>& qualityMessageTexts();
/// `text` with %1, %2, … replaced by args[0], args[1], … (a '%' not followed by a digit stays).
std::string qualityMessage(std::string_view text, std::initializer_list<std::string> args = {});

/// Time stamps: duplicates and intervals deviating more than 10 % from 1/fs.
void checkTimestamps(const Series& time, double fs, QualityReport& q);
/// Rows where every channel is exactly zero (a dropped packet from many amplifiers).
std::vector<std::uint8_t> findDropouts(const std::vector<const Series*>& channels);
/// Non-finite samples in any channel.
std::vector<std::uint8_t> findNonFinite(const std::vector<const Series*>& channels);
/// Saturation: runs of >= minRun samples pinned at a channel's extreme value. With `mask` (x.size()
/// long), sets mask[i] = 1 for the samples of those runs.
std::size_t countSaturated(const Series& x, std::size_t minRun = 5,
                           std::vector<std::uint8_t>* mask = nullptr);

}  // namespace swaylab
