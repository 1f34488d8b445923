#pragma once
// Texts for a clinician: quality messages and the reasons of null measures, each a code and its
// arguments. The English wording of every code is in one table (core/src/text.cpp); the CLI prints
// it, the trial file stores the code and the arguments, and the GUI translates by the code.
#include <string>
#include <string_view>
#include <vector>

namespace swaylab {

/// Marks a template's English wording for translation: scripts/update-translations runs lupdate
/// with this name as an alias of QT_TRANSLATE_NOOP.
#define SWAYLAB_TR_NOOP(context, text) text

struct Text {
    /// A template's code (textTemplates()); empty for a plain value.
    std::string code;
    /// A plain value: an argument (a number as core wrote it, a method id) or a whole text that has
    /// no code (a message stored by an older version, a reader's error).
    std::string value;
    /// The template's arguments %1, %2, ...; an argument may itself be a coded text.
    std::vector<Text> args;

    Text() = default;
    Text(std::string plainValue) : value(std::move(plainValue)) {}  // NOLINT: a plain value
    Text(const char*) = delete;  // a code or a value? say which: coded(code) or std::string
    /// The English wording, the arguments in their places.
    std::string english() const;
    bool empty() const { return code.empty() && value.empty(); }
    bool operator==(const Text&) const = default;
};

/// A coded text: `code` must be one of textTemplates() (checked: std::logic_error otherwise).
Text coded(std::string_view code, std::vector<Text> args = {});
/// A number as an argument, printed with %.<significant>g.
Text numberText(double v, int significant = 4);
/// A count as an argument.
Text countText(std::size_t n);

struct TextTemplate {
    const char* code;
    const char* english;  // with %1, %2, ... where the arguments go
};
/// Every template, in one table.
const std::vector<TextTemplate>& textTemplates();
/// The English wording of a code; nullptr for an unknown one (another version's).
const char* englishTemplate(std::string_view code);

/// The codes, for the call sites (a misspelt name does not compile).
namespace text_code {
inline constexpr const char* kNoSamples = "no_samples";
inline constexpr const char* kNoSampleRate = "no_sample_rate";
inline constexpr const char* kChannelsDiffer = "channels_differ";
inline constexpr const char* kNonFinite = "non_finite";
inline constexpr const char* kDropout = "dropout";
inline constexpr const char* kSaturation = "saturation";
inline constexpr const char* kLowFz = "low_fz";
inline constexpr const char* kGapInterpolated = "gap_interpolated";
inline constexpr const char* kNoValidSample = "no_valid_sample";
inline constexpr const char* kSegment = "segment";
inline constexpr const char* kNothingAfterTrim = "nothing_after_trim";
inline constexpr const char* kShortAnalysed = "short_analysed";
inline constexpr const char* kLowpassAboveRate = "lowpass_above_rate";
inline constexpr const char* kImuTilt = "imu_tilt";
inline constexpr const char* kImuInvalid = "imu_invalid";
inline constexpr const char* kImuOffset = "imu_offset";
inline constexpr const char* kImuPartial = "imu_partial";
inline constexpr const char* kForceOffset = "force_offset";
inline constexpr const char* kComEdges = "com_edges";
inline constexpr const char* kComImplausible = "com_implausible";
inline constexpr const char* kComImplausibleNoOffset = "com_implausible_no_offset";
inline constexpr const char* kTimeDuplicate = "time_duplicate";
inline constexpr const char* kTruncatedSource = "truncated_source";
inline constexpr const char* kTimeResampled = "time_resampled";
inline constexpr const char* kSwarii = "swarii";
inline constexpr const char* kNotComputed = "not_computed";
inline constexpr const char* kTimeNonuniform = "time_nonuniform";
inline constexpr const char* kNoPlateData = "no_plate_data";
inline constexpr const char* kNoValidSampleLong = "no_valid_sample_long";
inline constexpr const char* kTooShortForTrim = "too_short_for_trim";
inline constexpr const char* kTooShort = "too_short";
inline constexpr const char* kTooShortTimeDomain = "too_short_time_domain";
inline constexpr const char* kTooShortSpectrum = "too_short_spectrum";
inline constexpr const char* kTooShortDiffusion = "too_short_diffusion";
inline constexpr const char* kTooShortImu = "too_short_imu";
inline constexpr const char* kNoHeight = "no_height";
inline constexpr const char* kComNeedsImu = "com_needs_imu";
inline constexpr const char* kComNeedsForces = "com_needs_forces";
inline constexpr const char* kNotFinite = "not_finite";
inline constexpr const char* kZeroMeanDistance = "zero_mean_distance";
inline constexpr const char* kDegeneratePath = "degenerate_path";
inline constexpr const char* kConstantNoSpectrum = "constant_no_spectrum";
inline constexpr const char* kNoPowerInBand = "no_power_in_band";
inline constexpr const char* kNoSpectrum = "no_spectrum";
inline constexpr const char* kNonFiniteCom = "non_finite_com";
inline constexpr const char* kDegenerateDiffusion = "degenerate_diffusion";
inline constexpr const char* kLosNoCue = "los_no_cue";
inline constexpr const char* kLosTooShort = "los_too_short";
inline constexpr const char* kLosCueOutside = "los_cue_outside";
inline constexpr const char* kLosNoMovement = "los_no_movement";
inline constexpr const char* kLosNotApproaching = "los_not_approaching";
inline constexpr const char* kImuTooFew = "imu_too_few";
inline constexpr const char* kImuAccLengths = "imu_acc_lengths";
inline constexpr const char* kImuGyroLengths = "imu_gyro_lengths";
inline constexpr const char* kImuSensorHeight = "imu_sensor_height";
inline constexpr const char* kImuNotGravity = "imu_not_gravity";
inline constexpr const char* kHeightOutOfRange = "height_out_of_range";
inline constexpr const char* kMassOutOfRange = "mass_out_of_range";
inline constexpr const char* kNoCrossing = "no_crossing";
inline constexpr const char* kLinkLost = "link_lost";
inline constexpr const char* kLinkCorrupt = "link_corrupt";
inline constexpr const char* kLinkLate = "link_late";
inline constexpr const char* kEndedEarly = "ended_early";
}  // namespace text_code

}  // namespace swaylab
