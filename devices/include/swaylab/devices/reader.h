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
    std::size_t max_bytes = std::size_t{4} << 30;  // refuse larger files
    /// IMU HDF5 (APDM layout): which sensor axis is ap, ml and v (a right-handed mapping), e.g.
    /// "+x,+y,-z" (default: x forward, y right, z down) or "-z,+y,-x" for x down and z backwards.
    std::string imu_axes = "+x,+y,-z";
    std::string imu_sensor;  // sensor id under /Sensors; empty: the first one
};

/// A parser fed with a file's bytes in pieces: feed() reads what it can from the start of `bytes`
/// (all of it when `last`) and returns how many bytes it used; the unused rest comes again at the
/// start of the next piece. finish() returns the recording or throws ReadError.
class BlockParser {
  public:
    virtual ~BlockParser() = default;
    virtual std::size_t feed(std::string_view bytes, bool last) = 0;
    virtual Recording finish() = 0;
};

struct ReaderEntry {
    std::string name;  // e.g. "text", "c3d", "h5"
    std::string description;
    /// Returns true when the first bytes and the file name look like this format.
    std::function<bool(const std::string& path, const std::string& head)> sniff;
    std::function<Recording(const std::string& path, const ReadOptions& opt)> read;
    /// Optional: a parser fed with the file's bytes block by block (`size`: the file's size, 0 when
    /// unknown). Readers that have it read a file once, in blocks of FileBuffer::kBlock, for both
    /// parsing and a digest (readRecording with onBytes), in memory bounded by the block size.
    std::function<std::unique_ptr<BlockParser>(const std::string& path, const ReadOptions& opt,
                                               std::size_t size)>
        blocks;
};

/// Memory for reading files in blocks, kept from file to file (one per thread): after the first
/// file, reading is a copy from the page cache into memory already mapped and in cache, without
/// page faults (~11 µs each on the CI machine's virtual machine).
class FileBuffer {
  public:
    static constexpr std::size_t kBlock = std::size_t{64} << 10;
    FileBuffer() = default;
    ~FileBuffer();
    FileBuffer(const FileBuffer&) = delete;
    FileBuffer& operator=(const FileBuffer&) = delete;
    /// Grows to at least n bytes, keeping the content; throws std::bad_alloc.
    void reserve(std::size_t n);
    char* data() { return data_; }
    std::size_t capacity() const { return capacity_; }

  private:
    char* data_ = nullptr;
    std::size_t capacity_ = 0;
};

void registerReader(ReaderEntry e);

/// True when the first bytes of a file hold the HDF5 signature at offset 0, 512, 1024 or 2048 (where
/// it sits after a user block); `head` is what sniffers get (the first 4 kB).
bool looksHdf5(std::string_view head);
std::vector<std::string> readerNames();
/// Picks the reader (opt.format or auto-detection) and reads the file.
Recording readRecording(const std::string& path, const ReadOptions& opt = {});
/// The same, with the memory for its blocks, and the file's bytes handed in order to `onBytes` (may
/// be empty) while they are read. `sawAllBytes` says whether they were: true for readers that parse
/// blocks (text); false for the others, which read the file themselves (C3D, HDF5).
Recording readRecording(const std::string& path, const ReadOptions& opt, FileBuffer& buffer,
                        const std::function<void(std::string_view)>& onBytes, bool& sawAllBytes);

/// The delimited-text reader (CSV/TSV, BDS layout, AMTI-style exports, IMU CSV).
Recording readDelimitedText(const std::string& path, const ReadOptions& opt);
/// The delimited-text parser fed piece by piece (a file read in blocks, or all of it at once).
/// `sizeHint`, the whole input's size when known, sizes the columns from the first piece.
class DelimitedTextParser : public BlockParser {
  public:
    DelimitedTextParser(std::string name, ReadOptions opt, std::size_t sizeHint = 0);
    ~DelimitedTextParser() override;
    DelimitedTextParser(const DelimitedTextParser&) = delete;
    DelimitedTextParser& operator=(const DelimitedTextParser&) = delete;
    std::size_t feed(std::string_view bytes, bool last) override;
    /// The recording; throws ReadError (naming the input and line) when it is not one.
    Recording finish() override;

  private:
    struct State;
    std::unique_ptr<State> s_;
};

/// Rows of plain decimals are read with AVX-512 or SSE4.1 where the CPU has them, else by a scalar
/// reader; the values are bit-identical whichever reads them. decimalImplementation() names the one
/// in use ("avx512", "sse4.1" or "scalar"), decimalImplementations() those this CPU can run, best
/// first. useDecimalImplementation(name) selects one for tests and benchmarks ("" = the best again;
/// std::invalid_argument for one this CPU cannot run).
std::vector<std::string> decimalImplementations();
void useDecimalImplementation(const std::string& name);
const char* decimalImplementation();

/// Parses text already in memory (`name` is used in error messages).
Recording parseDelimitedText(const std::string& text, const std::string& name, const ReadOptions& opt);
Recording parseDelimitedTextView(std::string_view text, const std::string& name, const ReadOptions& opt);

}  // namespace swaylab
