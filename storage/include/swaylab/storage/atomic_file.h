#pragma once
// Atomic output: write to a temporary file beside the target, fsync, rename, fsync the folder.
// A crash or a full disk leaves either the old file or the new one, never half of one.
#include <functional>
#include <stdexcept>
#include <string>

namespace swaylab {

class StorageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Calls write(tmpPath) and then publishes tmpPath as `path`. Files get mode 0600.
/// On any failure the temporary file is removed and StorageError names `path` and the cause.
void writeAtomically(const std::string& path, const std::function<void(const std::string& tmpPath)>& write);
/// Writes bytes atomically.
void writeFileAtomically(const std::string& path, const std::string& bytes);
/// fsync of a file or folder by path; throws StorageError.
void syncPath(const std::string& path);

}  // namespace swaylab
