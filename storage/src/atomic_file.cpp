#include "swaylab/storage/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace swaylab {

void syncPath(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw StorageError(path + ": cannot open for fsync: " + std::strerror(errno));
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0 && err != EINVAL) throw StorageError(path + ": fsync failed: " + std::strerror(err));
}

void writeAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const std::string tmp =
        (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
    try {
        write(tmp);
        if (::chmod(tmp.c_str(), 0600) != 0)
            throw StorageError(tmp + ": chmod failed: " + std::strerror(errno));
        syncPath(tmp);
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            throw StorageError(path +
                               ": cannot rename the temporary file into place: " + std::strerror(errno));
        syncPath(dir.string());
    } catch (const StorageError&) {
        std::remove(tmp.c_str());
        throw;
    } catch (const std::exception& e) {
        std::remove(tmp.c_str());
        throw StorageError(path + ": " + e.what());
    }
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
    writeAtomically(path, [&](const std::string& tmp) {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) throw StorageError(tmp + ": cannot create: " + std::strerror(errno));
        const std::size_t w = std::fwrite(bytes.data(), 1, bytes.size(), f);
        const int flushErr = std::fflush(f);
        const int err = errno;
        std::fclose(f);
        if (w != bytes.size() || flushErr != 0)
            throw StorageError(path + ": write failed (disk full?): " + std::strerror(err));
    });
}

}  // namespace swaylab
