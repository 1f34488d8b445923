#pragma once
// What the trial-file writer and readers share: one lock for every HDF5 call (Debian's HDF5 is the
// serial, not thread-safe build), quiet HDF5 errors, and a closing handle.
#include <hdf5.h>

#include <functional>
#include <mutex>
#include <string>

namespace swaylab::h5 {

/// Held around every HDF5 call of SwayLab, so that a worker writing a trial and the GUI reading one
/// never overlap.
std::recursive_mutex& lock();
/// Turns HDF5's own error printing off (once): errors are reported through exceptions with context.
void quiet();

/// An HDF5 identifier closed by its close function at scope exit.
struct Handle {
    hid_t id = -1;
    herr_t (*close)(hid_t) = nullptr;
    Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (id >= 0 && close) close(id);
    }
    operator hid_t() const { return id; }
};

/// Every trial file SwayLab writes ends with a seal after the HDF5 image (HDF5 ignores bytes past its
/// end of file): a magic word and the SHA-256 of the bytes before it, so that any damage is found
/// before HDF5 parses the file (HDF5 itself crashes or hangs on some damaged files).
/// The second seal ("SWAYLAB-SEAL2") also says that the file stores every string fixed-length:
/// nothing in it is read through HDF5's global heap, whose damage crashes HDF5 (H5HG_read) even
/// under a valid seal. Files with the first seal (variable-length strings) are parsed in a child
/// process first, as unsealed ones are.
/// Appends the seal to a file image; `fixedStrings`: the second seal.
void seal(std::string& image, bool fixedStrings);

/// An HDF5 file opened read-only from its bytes in memory, after they were checked: a sealed file by
/// its digest (ReadError "damaged" when it does not match); a file that is not sealed with the
/// second seal, or any file when `untrusted`, also by parsing it first in a child process with a
/// time and memory limit, running `check` there (ReadError when it fails, crashes, hangs or runs
/// out of memory). Call under lock().
class SafeFile {
  public:
    SafeFile(const std::string& path, std::size_t maxBytes, const std::function<void(hid_t)>& check,
             bool untrusted = true);
    ~SafeFile();
    SafeFile(const SafeFile&) = delete;
    SafeFile& operator=(const SafeFile&) = delete;
    hid_t id() const { return file_; }
    /// The file's size in bytes (for checks of declared sizes).
    std::size_t size() const { return size_; }
    bool sealed() const { return sealed_; }
    /// Sealed as storing every string fixed-length: a variable-length string in it is damage.
    bool fixedStrings() const { return fixedStrings_; }

  private:
    hid_t file_ = -1;
    std::size_t size_ = 0;
    bool sealed_ = false, fixedStrings_ = false;
};

/// 10^k for the integer storage of series (value = stored / 10^decimal_scale, schema 2).
inline constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

}  // namespace swaylab::h5
