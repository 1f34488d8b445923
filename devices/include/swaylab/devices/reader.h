#pragma once
// One reader interface for every file format: adding a format means registering one ReaderEntry.
// Readers never crash on bad input: they throw ReadError naming the file, the place (line, column
// or byte offset) and what was expected. No allocation is larger than the file size justifies.
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "swaylab/core/types.h"

namespace swaylab {

class ReadError : public std::runtime_error {
  public:
    ReadError(const std::string& file, const std::string& where, const std::string& what)
        : std::runtime_error(file + (where.empty() ? "" : ":" + where) + ": " + what),
          file_(file),
          where_(where) {}
    const std::string& file() const { return file_; }
    const std::string& where() const { return where_; }

  private:
    std::string file_, where_;
};

struct ReadOptions {
    std::string format = "auto";                   // auto, text, or a registered name
    std::map<std::string, std::string> columns;    // role → header (--column ROLE=HEADER)
    std::map<std::string, std::string> units;      // role → unit (--unit ROLE=UNIT)
    std::optional<double> rate_hz;                 // when the file has no time column
    std::size_t max_bytes = std::size_t{2} << 30;  // refuse larger files
    /// IMU readers: which sensor axis is ap, ml and v (a right-handed mapping, imu_axes.h), e.g.
    /// "+x,+y,-z" for x forward, y right, z down. Empty: the format's default (APDM HDF5 +x,+y,-z;
    /// a phone export the axes of `imu_placement`).
    std::string imu_axes;
    /// Phone exports: where the phone is worn, top edge up: lower-back (default) or sternum.
    std::string imu_placement;
    std::string imu_sensor;  // sensor id under /Sensors; empty: the first one
};

struct ReaderEntry {
    std::string name;  // e.g. "text", "c3d", "h5"
    std::string description;
    /// Returns true when the first bytes (up to 4 kB) and the file name look like this format.
    std::function<bool(const std::string& path, const std::string& head)> sniff;
    std::function<Recording(const std::string& path, const ReadOptions& opt)> read;
};

/// Adds a format (or replaces the one of that name); binary formats are sniffed before text.
void registerReader(ReaderEntry e);
std::vector<std::string> readerNames();

/// True when the first bytes of a file hold the HDF5 signature at offset 0, 512, 1024 or 2048 (where
/// it sits after a user block).
bool looksHdf5(std::string_view head);

/// Picks the reader (opt.format or auto-detection from the first bytes) and reads the file.
Recording readRecording(const std::string& path, const ReadOptions& opt = {});

/// The bytes of a regular file, at most maxBytes: a folder, a pipe, a device or a socket is refused
/// (nothing blocks waiting for a writer), as is a larger file. ReadError names the file.
std::string readFileBytes(const std::string& path, std::size_t maxBytes);
/// A regular file's first bytes (up to `n`), for sniffing; the same refusals as readFileBytes.
std::string readFileHead(const std::string& path, std::size_t n);

/// Smartphone IMU exports (phone_reader.cpp): a phyphox or Sensor Logger folder, zip or CSV file,
/// resampled onto a uniform grid, axes mapped with `imu_axes` or `imu_placement`.
Recording readPhoneExport(const std::string& path, const ReadOptions& opt);
/// A zip archive, or a CSV whose header is a phone sensor table (time in s, then x, y, z with an
/// acceleration or angular-rate unit; or Sensor Logger's time, seconds_elapsed, z, y, x).
bool looksPhoneExport(const std::string& path, const std::string& head);

/// The delimited-text reader (CSV/TSV, BDS/PDS layouts, AMTI-style exports, IMU CSV).
Recording readDelimitedText(const std::string& path, const ReadOptions& opt);
/// The same for text already in memory (`name` is used in error messages).
Recording parseDelimitedText(std::string_view text, const std::string& name, const ReadOptions& opt);

}  // namespace swaylab
