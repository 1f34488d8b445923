#pragma once
// What a device hands to the GUI and storage: one block of consecutive samples, never one sample.
#include <cstdint>

#include "swaylab/core/types.h"

namespace swaylab {

struct SampleBlock {
    std::uint64_t sequence = 0;  // per-device block counter from 0; a gap means blocks were lost
    double device_time = 0.0;    // [s] device clock at the first plate sample of the block
    double host_time = 0.0;      // [s] host steady clock when the block was handed over
    /// The samples: plates / load cells / IMU as in a Recording (same units and frames).
    Recording data;
    std::size_t plateSamples() const { return data.samples(); }
};

/// Appends a block's samples to a recording being accumulated; the first block also gives the
/// recording its rates, geometry and subject. Every block's metadata is merged in (a later value of a
/// key replaces the earlier one: a device's running counters).
void appendBlock(Recording& into, const Recording& block);
/// The time [s] up to which every stream of a recording being accumulated has samples: the smaller
/// of the plate's and the IMU's next sample time (stamps, else i/fs); nullopt before any sample.
std::optional<double> recordedUntil(const Recording& r);
/// The time [s] of a recording's first sample: the plate's first stamp, else the IMU's, else 0.
double recordedFrom(const Recording& r);
/// Keeps the samples stamped before `end_s` (plate and IMU each by its own stamps, else i/fs); what
/// `record --duration` keeps.
void truncateRecording(Recording& r, double end_s);

}  // namespace swaylab
