#pragma once
// What the trial-file writer and readers share: one lock for every HDF5 call (Debian's HDF5 is the
// serial, not thread-safe build), quiet HDF5 errors, and a closing handle.
#include <hdf5.h>

#include <mutex>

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

/// 10^k for the integer storage of series (value = stored / 10^decimal_scale, schema 2).
inline constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

}  // namespace swaylab::h5
