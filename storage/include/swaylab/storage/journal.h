#pragma once
// Acquisition journal: <study>/journal/<uuid>.part, append-only while recording.
//
// Layout: "SWJOURN1" (8 bytes), u32 header length, header JSON (trial info, rates, geometry,
// subject), then blocks: u32 magic "BLK1", u32 payload length, u32 CRC-32 of the payload, payload.
// Payload: u64 sequence, then groups {u8 id, u32 count, count × channels × f64}: 1 = plate 0
// (fx fy fz mx my mz), 2 = load cells (tl tr bl br), 3 = IMU (acc ap ml v, gyro ap ml v), 6 = IMU
// without a gyroscope (acc ap ml v), 4 = the plate's time stamps [s], 5 = the IMU's time stamps [s]
// (the device's own clock: another rate, a gap of the link stays a gap after recovery).
// Recovery keeps every whole block: a kill loses only the block being written (the writer flushes
// and fdatasyncs at least every `flushSeconds`), damage in the middle only the blocks it touches.
#include <cstdint>
#include <memory>
#include <string>

#include "swaylab/devices/sample_block.h"
#include "swaylab/storage/trial_file.h"

namespace swaylab {

class JournalWriter {
  public:
    /// Creates the journal (mode 0600); throws StorageError.
    JournalWriter(const std::string& path, const Recording& layout, const TrialInfo& info,
                  double flushSeconds = 0.25);
    ~JournalWriter();
    JournalWriter(const JournalWriter&) = delete;
    JournalWriter& operator=(const JournalWriter&) = delete;
    /// Appends one block; flushes to disk when the flush interval has passed. Throws StorageError
    /// (disk full, I/O error) naming the file.
    void append(const SampleBlock& b);
    void flush();
    const std::string& path() const { return path_; }
    std::uint64_t bytes() const { return bytes_; }

  private:
    std::string path_;
    int fd_ = -1;
    double flushSeconds_;
    double lastFlush_ = 0;
    std::uint64_t bytes_ = 0;
    std::string buffer_;
};

/// A JournalWriter in its own thread, for the GUI: push() only queues the block (the GUI thread
/// never waits for the disk); the thread appends and flushes (fdatasync) at least every
/// `flushSeconds`. A write error (disk full) is kept and reported by error(); the samples are still
/// in the caller's memory. The destructor writes what is queued and closes the journal; remove()
/// then deletes it (once the trial is stored). Not copyable; one producer thread.
class AsyncJournal {
  public:
    AsyncJournal(const std::string& path, const Recording& layout, const TrialInfo& info,
                 double flushSeconds = 0.25);
    ~AsyncJournal();
    AsyncJournal(const AsyncJournal&) = delete;
    AsyncJournal& operator=(const AsyncJournal&) = delete;
    void push(SampleBlock b);
    /// Writes what is queued, closes the journal and deletes the file (the trial is stored).
    void remove();
    /// Empty while all is well, else the first error (names the file).
    std::string error() const;
    const std::string& path() const { return path_; }

  private:
    struct State;
    std::string path_;
    std::unique_ptr<State> s_;
};

/// Damage inside a journal, skipped by the reader: the whole blocks before and after it are kept.
struct JournalGap {
    std::size_t at_sample = 0;         // the first sample after the damage (plate or load cells)
    std::size_t bytes = 0;             // bytes skipped
    std::uint64_t blocks = 0;          // blocks lost, from the blocks' sequence numbers
    std::size_t samples_estimate = 0;  // samples lost: blocks × the samples of the block after
};

struct RecoveredJournal {
    Recording recording;
    TrialInfo info;
    std::size_t blocks = 0;          // whole blocks read
    std::vector<JournalGap> gaps;    // damage in the middle, skipped
    bool truncated = false;          // ended in an incomplete or corrupt block
    std::size_t trailing_bytes = 0;  // the bytes of that last block
    /// One line for the user: what was recovered and what was lost (empty when nothing was).
    std::string lossText() const;
};

/// Reads a journal; throws ReadError when even the header is unreadable.
RecoveredJournal readJournal(const std::string& path);

std::uint32_t crc32(const void* data, std::size_t n);

}  // namespace swaylab
