#pragma once
// One reader interface for every file format: adding a format means registering one ReaderEntry.
// Readers never crash on bad input: they throw ReadError naming the file, the place (line, column
// or byte offset) and what was expected. No allocation is larger than the file size justifies.
#include <functional>
#include <map>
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
    std::size_t max_bytes = std::size_t{4} << 30;  // refuse larger files
    /// IMU HDF5 (APDM layout): which sensor axis is ap, ml and v (a right-handed mapping), e.g.
    /// "+x,+y,-z" (default: x forward, y right, z down) or "-z,+y,-x" for x down and z backwards.
    std::string imu_axes = "+x,+y,-z";
    std::string imu_sensor;  // sensor id under /Sensors; empty: the first one
};

struct ReaderEntry {
    std::string name;  // e.g. "text", "c3d", "h5"
    std::string description;
    /// Returns true when the first bytes and the file name look like this format.
    std::function<bool(const std::string& path, const std::string& head)> sniff;
    std::function<Recording(const std::string& path, const ReadOptions& opt)> read;
    /// Optional: parses the file's bytes already in memory (`path` for messages only). Readers that
    /// have it let readRecording(path, opt, buffer, bytes) read a file once for parsing and digest.
    std::function<Recording(std::string_view bytes, const std::string& path, const ReadOptions& opt)> parse;
};

/// A reusable buffer for whole files, kept from file to file: after the first file, reading a 0.5-MB
/// file is one copy from the page cache into memory already mapped, without page faults (~11 µs
/// each on the CI machine's virtual machine). One per thread. (Pre-faulting it with MAP_POPULATE was
/// measured slower: 2.2 ms instead of 0.6 ms to read and parse a 60-s BDS trial, populate included.)
class FileBuffer {
  public:
    FileBuffer() = default;
    ~FileBuffer();
    FileBuffer(const FileBuffer&) = delete;
    FileBuffer& operator=(const FileBuffer&) = delete;
    /// The whole content of the regular file `path` (valid until the next read); throws ReadError
    /// naming the file when it cannot be opened or read, or is larger than maxBytes.
    std::string_view read(const std::string& path, std::size_t maxBytes);

  private:
    char* data_ = nullptr;
    std::size_t capacity_ = 0;
};

void registerReader(ReaderEntry e);
std::vector<std::string> readerNames();
/// Picks the reader (opt.format or auto-detection) and reads the file.
Recording readRecording(const std::string& path, const ReadOptions& opt = {});
/// The same, reading the file only once into `buffer` when the chosen reader parses from memory:
/// `bytes` is then the file's content (for its digest), else empty with a null data() (the reader
/// read the file itself, or it is not a regular file).
Recording readRecording(const std::string& path, const ReadOptions& opt, FileBuffer& buffer,
                        std::string_view& bytes);

/// The delimited-text reader (CSV/TSV, BDS layout, AMTI-style exports, IMU CSV).
Recording readDelimitedText(const std::string& path, const ReadOptions& opt);
/// Parses text already in memory (`name` is used in error messages).
Recording parseDelimitedText(const std::string& text, const std::string& name, const ReadOptions& opt);
Recording parseDelimitedTextView(std::string_view text, const std::string& name, const ReadOptions& opt);

}  // namespace swaylab
