#include "swaylab/core/text.h"

#include <cstdio>
#include <stdexcept>

namespace swaylab {

const std::vector<TextTemplate>& textTemplates() {
    static const std::vector<TextTemplate> all = {
        {"no_samples", SWAYLAB_TR_NOOP("Quality", "no samples")},
        {"no_sample_rate", SWAYLAB_TR_NOOP("Quality", "no sample rate")},
        {"channels_differ", SWAYLAB_TR_NOOP("Quality", "channels differ in length")},
        {"non_finite", SWAYLAB_TR_NOOP("Quality", "%1 sample(s) with NaN or infinite values (masked)")},
        {"dropout",
         SWAYLAB_TR_NOOP("Quality",
                         "%1 row(s) where every channel is exactly zero (dropped packets, masked)")},
        {"saturation",
         SWAYLAB_TR_NOOP("Quality",
                         "%1 sample(s) pinned at a channel's extreme value (amplifier saturation?)")},
        {"low_fz",
         SWAYLAB_TR_NOOP(
             "Quality",
             "%1 sample(s) with vertical force below %2 N (off the plate or stepping; COP masked)")},
        {"gap_interpolated",
         SWAYLAB_TR_NOOP("Quality", "%1 masked sample(s) in gaps <= %2 s linearly interpolated")},
        {"no_valid_sample", SWAYLAB_TR_NOOP("Quality", "no valid sample")},
        {"segment", SWAYLAB_TR_NOOP("Quality", "analysis restricted to the longest valid stretch %1–%2 s")},
        {"nothing_after_trim", SWAYLAB_TR_NOOP("Quality", "nothing left after trimming")},
        {"short_analysed", SWAYLAB_TR_NOOP("Quality", "analysed part lasts %1 s: some measures are null")},
        {"lowpass_above_rate", SWAYLAB_TR_NOOP("Quality", "--lowpass %1 Hz must be below 0.45·fs = %2 Hz")},
        {"imu_tilt", SWAYLAB_TR_NOOP("Quality", "IMU mounting tilt corrected: %1° forward, %2° right")},
        {"imu_invalid", SWAYLAB_TR_NOOP("Quality", "IMU not analysed: %1")},
        {"truncated_source", SWAYLAB_TR_NOOP("Quality",
                                             "truncated file: %1 of the %2 frames its header announces are "
                                             "there; the recording is analysed up to where it stops")},
        {"force_offset",
         SWAYLAB_TR_NOOP("Quality",
                         "horizontal force offset removed before the force-based COM estimates: %1 N ap, %2 "
                         "N ml (the mean reaction force over the analysed part)")},
        {"com_edges", SWAYLAB_TR_NOOP("Quality", "%1 COM sample(s) at the edges are less reliable (%2)")},
        {"com_implausible", SWAYLAB_TR_NOOP("Quality",
                                            "COM %1 implausible: its %2 range %3 mm is more than twice the "
                                            "COP's (%4 mm); the integrated horizontal force drifted")},
        {"com_implausible_no_offset",
         SWAYLAB_TR_NOOP("Quality",
                         "COM %1 implausible: its %2 range %3 mm is more than twice the COP's (%4 mm); the "
                         "integrated horizontal force drifted (--force-offset mean removes an offset)")},
        {"time_duplicate",
         SWAYLAB_TR_NOOP(
             "Quality",
             "%1 duplicate or backward time stamp(s); samples taken as uniform at the nominal rate")},
        {"time_nonuniform",
         SWAYLAB_TR_NOOP("Quality", "%1 sampling interval(s) off the nominal 1/fs by more than 10 %")},
        {"time_resampled",
         SWAYLAB_TR_NOOP("Quality",
                         "%1 samples on irregular time stamps (median rate %2 Hz) resampled to %3 Hz by "
                         "linear interpolation on the stamps; %4 grid point(s) in gaps left missing")},
        {"not_computed", SWAYLAB_TR_NOOP("Quality", "not computed for this recording")},
        {"swarii",
         SWAYLAB_TR_NOOP("Quality",
                         "resampled to %1 Hz by SWARII (Audiffren & Contal 2016): %2 sample(s) dropped as "
                         "artefacts, %3 empty window(s) interpolated, the first sample at %4 s")},
        {"imu_offset", SWAYLAB_TR_NOOP("Quality",
                                       "IMU placed on the plate's time by the time stamps: it starts %1 s "
                                       "after the plate (negative: before)")},
        {"imu_partial", SWAYLAB_TR_NOOP("Quality",
                                        "the IMU covers %1 s of the %2 s analysed: its measures are from "
                                        "those seconds, and the IMU COM is held outside them")},
        {"no_plate_data", SWAYLAB_TR_NOOP("Quality", "no force-plate or COP data in this recording")},
        {"no_valid_sample_long",
         SWAYLAB_TR_NOOP("Quality", "no valid sample (no load on the plate, or all values invalid)")},
        {"too_short_for_trim", SWAYLAB_TR_NOOP("Quality", "trial too short for --trim %1 s")},
        {"too_short", SWAYLAB_TR_NOOP("Quality", "trial too short")},
        {"too_short_time_domain", SWAYLAB_TR_NOOP("Quality", "trial too short: %1 s < %2 s")},
        {"too_short_spectrum", SWAYLAB_TR_NOOP("Quality", "trial too short for a spectrum: %1 s < %2 s")},
        {"too_short_diffusion",
         SWAYLAB_TR_NOOP("Quality", "trial too short for diffusion analysis: %1 s < %2 s")},
        {"too_short_imu", SWAYLAB_TR_NOOP("Quality", "IMU trial too short: %1 s")},
        {"no_height", SWAYLAB_TR_NOOP("Quality", "body height unknown: give --height-cm")},
        {"com_needs_imu", SWAYLAB_TR_NOOP("Quality", "COM method %1 needs an IMU")},
        {"com_needs_forces",
         SWAYLAB_TR_NOOP("Quality", "COM method %1 needs horizontal forces and body mass")},
        {"not_finite", SWAYLAB_TR_NOOP("Quality", "not finite")},
        {"zero_mean_distance", SWAYLAB_TR_NOOP("Quality", "zero mean distance (constant signal)")},
        {"degenerate_path", SWAYLAB_TR_NOOP("Quality", "degenerate path (constant signal)")},
        {"constant_no_spectrum", SWAYLAB_TR_NOOP("Quality", "constant signal: no spectrum")},
        {"no_power_in_band", SWAYLAB_TR_NOOP("Quality", "no power in the band (constant signal)")},
        {"no_spectrum", SWAYLAB_TR_NOOP("Quality", "no spectrum")},
        {"non_finite_com", SWAYLAB_TR_NOOP("Quality", "non-finite COM")},
        {"degenerate_diffusion",
         SWAYLAB_TR_NOOP("Quality", "degenerate diffusion plot (constant signal or too few lags)")},
        {"los_no_cue", SWAYLAB_TR_NOOP("Quality", "no cue for this direction")},
        {"los_too_short", SWAYLAB_TR_NOOP("Quality", "recording too short or without a sample rate")},
        {"los_cue_outside", SWAYLAB_TR_NOOP("Quality", "cue outside the recording")},
        {"los_no_movement", SWAYLAB_TR_NOOP("Quality", "no movement toward the target within the window")},
        {"los_not_approaching", SWAYLAB_TR_NOOP("Quality", "the first movement did not approach the target")},
        {"imu_too_few", SWAYLAB_TR_NOOP("Quality", "IMU: too few samples or no sample rate")},
        {"imu_acc_lengths", SWAYLAB_TR_NOOP("Quality", "IMU: accelerometer channels differ in length")},
        {"imu_gyro_lengths", SWAYLAB_TR_NOOP("Quality", "IMU: gyroscope channels differ in length")},
        {"imu_sensor_height", SWAYLAB_TR_NOOP("Quality", "IMU: sensor height must be > 0.1 m")},
        {"imu_not_gravity",
         SWAYLAB_TR_NOOP(
             "Quality",
             "IMU: mean acceleration %1 m/s² is far from gravity (sensor not static, or not in m/s²)")},
        {"height_out_of_range", SWAYLAB_TR_NOOP("Quality", "height %1 m is outside 0.5–2.5 m")},
        {"mass_out_of_range", SWAYLAB_TR_NOOP("Quality", "mass %1 kg is outside 10–300 kg")},
        {"no_crossing", SWAYLAB_TR_NOOP("Quality", "fits do not intersect within the lag range")},
        {"link_lost",
         SWAYLAB_TR_NOOP(
             "Quality", "%1 sample(s) lost on the device's link in %2 gap(s); the time axis keeps the gaps")},
        {"link_corrupt",
         SWAYLAB_TR_NOOP(
             "Quality",
             "%1 line(s) from the device dropped: %2 with a wrong checksum, %3 not protocol lines")},
        {"link_late",
         SWAYLAB_TR_NOOP("Quality", "%1 sample(s) from the device came late or twice (dropped)")},
        {"ended_early", SWAYLAB_TR_NOOP("Quality", "the recording ended early: %1")},
    };
    return all;
}

const char* englishTemplate(std::string_view code) {
    for (const auto& t : textTemplates())
        if (code == t.code) return t.english;
    return nullptr;
}

Text coded(std::string_view code, std::vector<Text> args) {
    if (!englishTemplate(code)) throw std::logic_error("no text template '" + std::string(code) + "'");
    Text t;
    t.code = code;
    t.args = std::move(args);
    return t;
}

Text numberText(double v, int significant) {
    char b[40];
    std::snprintf(b, sizeof b, "%.*g", significant, v);
    return Text(std::string(b));
}

Text countText(std::size_t n) {
    return Text(std::to_string(n));
}

std::string Text::english() const {
    if (code.empty()) return value;
    const char* t = englishTemplate(code);
    if (!t) return code;  // another version's code: the code is all there is to say
    const std::string_view tpl(t);
    std::string out;
    for (std::size_t i = 0; i < tpl.size(); ++i) {
        if (tpl[i] == '%' && i + 1 < tpl.size() && tpl[i + 1] >= '1' && tpl[i + 1] <= '9') {
            const auto k = static_cast<std::size_t>(tpl[i + 1] - '1');
            if (k < args.size()) out += args[k].english();
            ++i;
        } else {
            out += tpl[i];
        }
    }
    return out;
}

}  // namespace swaylab
