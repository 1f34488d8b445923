#pragma once
// One HDF5 file per trial (schema: docs/trial-file.md). Self-describing and complete: raw channels,
// geometry and sign conventions, rates and units, subject snapshot, protocol, results and the
// conventions they were computed with, software version and time stamps.
#include <map>
#include <optional>
#include <string>

#include "swaylab/core/analysis.h"
#include "swaylab/storage/atomic_file.h"

namespace swaylab {

inline constexpr int kTrialSchemaVersion = 2;  // 2: integer storage with decimal_scale
/// Trial files larger than this are refused (a 10-min 1-kHz trial with an IMU is ~20 MB).
inline constexpr std::size_t kMaxTrialFileBytes = std::size_t{1} << 30;

struct TrialInfo {
    std::string uuid;
    std::string patient_id;
    std::string protocol;   // e.g. quiet-stance, romberg
    std::string condition;  // eo-firm, ...
    int repetition = 1;
    std::string status = "complete";  // complete | aborted | recovered
    std::string device;               // device id
    std::string recorded_utc;         // ISO 8601
    std::string examiner;
    std::string notes;
};

/// Writes atomically (temporary file, fsync, rename). Raw channels are float64, chunked, shuffled
/// and deflate-compressed. Throws StorageError with the path and the cause.
void writeTrialFile(const std::string& path, const Recording& rec, const TrialInfo& info,
                    const TrialResult* result = nullptr);

struct StoredMeasure {
    std::string id, unit;
    Text reason;  // why value is empty
    std::optional<double> value;
};

struct TrialFileContents {
    Recording recording;
    TrialInfo info;
    int schema_version = 0;
    std::string software_version;
    std::vector<std::pair<std::string, std::string>> conventions;  // as recorded with the results
    std::vector<StoredMeasure> measures;
    /// The quality flags as stored: their spans are empty in a file written before they were
    /// stored, and their texts plain English in one written before texts were coded.
    std::vector<QualityFlag> quality;
};

/// Reads a trial file; throws ReadError (file and HDF5 object path) for missing or malformed parts.
/// Replaces the results and derived series of an existing trial file (batch re-analysis): the
/// recording's groups are copied from the file as stored, without decompressing them; the header is
/// written anew from `info` (and `rec` for the condition). Atomic, like writeTrialFile.
void rewriteTrialResults(const std::string& path, const Recording& rec, const TrialInfo& info,
                         const TrialResult& result);
/// Where a trial file comes from. HDF5 is not safe on every damaged structure (the fuzzer found
/// crashes inside it), so a file from outside — given on the command line, imported, found in
/// trials/ by an index rebuild — is parsed first in a child process with a time and memory limit,
/// whatever its seal says; a file SwayLab wrote into its own study (trials/<uuid>.h5, read by the
/// review, the report, exports and re-analysis) is read in-process once its seal matches.
enum class TrialSource { Outside, OwnStudy };
/// `withTruth` = false skips the simulator's ground-truth series (not needed to re-analyse).
TrialFileContents readTrialFile(const std::string& path, bool withTruth = true,
                                TrialSource source = TrialSource::Outside);

/// Reads an IMU recording in the APDM-style layout /Sensors/<id>/{Accelerometer, Gyroscope, Time}
/// (N×3 float64 in m/s² and rad/s, Time in µs). Axes mapped with ReadOptions::imu_axes; the gyroscope
/// axis about ml gives the ap sway rate (right-hand rule in (ap, v, ml)). Throws ReadError.
Recording readImuHdf5(const std::string& path, const std::string& axes = "+x,+y,-z",
                      const std::string& sensor = {});

/// Registers the "h5" reader with the device layer's reader registry.
void registerStorageReaders();

}  // namespace swaylab
