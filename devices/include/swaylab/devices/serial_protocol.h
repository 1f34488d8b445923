#pragma once
// The SwayLab serial line protocol (docs/serial-protocol.md, versions 1 and 2) without the port: the
// grammar of a line, the header's validation (channels, units, geometry), and a decoder that turns
// lines into time-stamped samples and counts every fault of the link. Pure and single-threaded: the
// serial device drives it in its worker thread; the tests and the fuzzer feed it lines directly.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swaylab/core/quality.h"
#include "swaylab/core/types.h"

namespace swaylab::serial {

inline constexpr std::size_t kMaxLineBytes = 512;  // including the '\n'
inline constexpr std::size_t kMaxChannels = 16;    // per stream
inline constexpr double kMaxRateHz = 10000;

/// One channel as the header declares it; values are converted to SI with `to_si`.
struct Channel {
    std::string name;         // tl tr bl br fx fy fz mx my mz acc_ap ... gyro_v
    std::string unit;         // as sent ("kg", "deg/s"); empty for a version-1 channel without one
    double to_si = 1.0;       // SI value = value × to_si
    double resolution = 0.0;  // [SI unit] the smallest step the device sends; 0 if not declared (v1)
};

/// A stream: the plate's (P lines) or the IMU's (I lines).
struct Stream {
    double rate_hz = 0;
    std::vector<Channel> channels;
    bool present() const { return !channels.empty(); }
};

struct Header {
    int version = 0;
    std::string device;  // DEVICE=
    /// Version 2: the P and I streams. Version 1: every channel in `plate` (one line, one rate) and
    /// `one_stream` set; the IMU channels then share the plate's time stamps.
    Stream plate, imu;
    bool one_stream = false;
    std::optional<double> cells_ap_m, cells_ml_m;  // CELLS= [m]
    std::optional<double> depth_m;                 // DEPTH= [m], transducer origin below the surface
    std::optional<double> size_ap_m, size_ml_m;    // SIZE= [m]
    std::optional<double> imu_height_m;            // IMU_HEIGHT= [m] above the ankle
    std::string text;                              // the line as sent, without "*hh"
    bool hasLoadCells() const;
    bool hasSixAxis() const;
    bool hasImu() const;
    bool hasPlate() const { return hasLoadCells() || hasSixAxis(); }
};

/// One line of the protocol, parsed (not yet checked against a header).
struct Line {
    enum Kind { Header, Data, Garbage, BadChecksum, BadHeader } kind = Garbage;
    serial::Header header;  // Header
    char stream = 0;        // Data: 'P', 'I', or 0 for a version-1 line
    std::uint32_t seq = 0;  // Data
    std::vector<double> values;
    std::string error;  // Garbage, BadChecksum, BadHeader: why, in one line
};

/// Parses one line (a trailing "\r\n" or "\n" is ignored).
Line parseLine(std::string_view line);
/// The checksum of a payload: the XOR of its bytes as two upper-case hex digits.
std::string checksum(std::string_view payload);

/// What the decoder counted on the link. `lost` counts samples missing between sequence numbers
/// (a dropped or corrupted line, a line the device never sent).
struct LinkCounters {
    std::uint64_t lines = 0, garbage = 0, checksum = 0, before_header = 0;
    std::uint64_t gaps = 0, lost = 0, late = 0, duplicate = 0;
    std::uint64_t plate_samples = 0, imu_samples = 0;
    std::uint64_t samples() const { return plate_samples + imu_samples; }
    std::uint64_t faults() const { return garbage + checksum + gaps + late + duplicate; }
};

/// Lines in, samples out. Samples are stamped by their sequence numbers (sample k at k / rate), so a
/// gap stays a gap; what the link did wrong is counted and goes with the samples as metadata.
class Decoder {
  public:
    enum class Event {
        Header,        // a valid header (the first, or the same again)
        Sample,        // a sample was kept
        Garbage,       // a line that is not a protocol line, or values that do not fit the header
        Checksum,      // a wrong checksum
        Gap,           // a sample kept after lost ones
        Late,          // an older sample (dropped)
        Duplicate,     // the same sample again (dropped)
        BeforeHeader,  // a data line before any header (dropped, counted once)
        Fatal,         // a header refused, or a changed header once samples arrived: stop
    };
    /// Feeds one line (without its '\n'). After Fatal, everything is ignored (fatal() says why).
    Event feed(std::string_view line);
    const std::optional<Header>& header() const { return header_; }
    const LinkCounters& counters() const { return counters_; }
    const std::string& fatal() const { return fatal_; }
    /// The last event's detail, for a message (e.g. "3 sample(s) lost before P#120").
    const std::string& detail() const { return detail_; }
    /// Device time [s] of the newest sample kept, on either stream; nullopt before the first.
    std::optional<double> lastTime() const { return lastTime_; }
    /// The samples kept since the last call, as a recording block (rates, geometry, channels in SI,
    /// time stamps, and the link's metadata so far: device.*, channel.*, link.*). A block with no
    /// samples still carries the metadata.
    Recording takeBlock();
    /// The link's metadata so far (what takeBlock() attaches).
    std::map<std::string, std::string> metadata() const;

  private:
    struct StreamState {
        bool started = false;
        std::uint32_t last = 0;   // raw sequence number of the newest sample
        std::uint64_t index = 0;  // unwrapped
    };
    /// Gives a block its layout (rates, channels, geometry) from the header, once.
    void layout(Recording& b) const;
    void fail(std::string why);
    std::optional<Header> header_;
    LinkCounters counters_;
    std::string fatal_, detail_;
    StreamState plate_, imu_;
    std::optional<double> lastTime_;
    Recording block_;
    std::vector<std::string> gapSpans_;
};

}  // namespace swaylab::serial
