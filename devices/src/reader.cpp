#include "swaylab/devices/reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "swaylab/devices/c3d_reader.h"

namespace swaylab {
namespace {

std::mutex& registryMutex() {
    static std::mutex m;
    return m;
}

bool looksText(const std::string&, const std::string& head) {
    // Printable text with at least one delimiter in the first line.
    const std::string first = head.substr(0, head.find('\n'));
    if (first.find_first_of(",;\t ") == std::string::npos) return false;
    return std::all_of(head.begin(), head.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 || c == '\n' || c == '\r' || c == '\t';
    });
}

bool looksC3d(const std::string& path, const std::string& head) {
    const bool ext = path.size() > 4 && (path.ends_with(".c3d") || path.ends_with(".C3D"));
    // Byte 0: the parameter block's number (small, never printable text); byte 1: the C3D key 0x50.
    const auto b0 = static_cast<unsigned char>(head.empty() ? 0 : head[0]);
    return head.size() >= 2 && static_cast<unsigned char>(head[1]) == 0x50 && b0 >= 2 && b0 < 0x20 &&
           (ext || head.size() >= 512);
}

std::vector<ReaderEntry>& registry() {
    static std::vector<ReaderEntry> r = {
        {"c3d", "C3D (c3d.org) with force platforms of types 1–4", looksC3d, readC3d},
        {"phone", "smartphone IMU export (phyphox, Sensor Logger): a folder, a zip or one CSV",
         looksPhoneExport, readPhoneExport},
        {"text", "delimited text with a header row (CSV, TSV, BDS/PDS/AMTI layouts, IMU CSV)", looksText,
         readDelimitedText},
    };
    return r;
}

// An open file descriptor, closed on scope exit.
struct Fd {
    int fd = -1;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

// Opens a regular file for reading: O_NONBLOCK so that a FIFO without a writer does not block the
// open itself, then refused like any non-regular file. Returns its size through `size`.
Fd openRegular(const std::string& path, std::size_t& size) {
    Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
    if (f.fd < 0) {
        const int e = errno;
        throw ReadError(path, "",
                        e == ENOENT ? "missing: no such file"
                                    : std::string("cannot open the file (") + std::strerror(e) + ")");
    }
    struct stat st {};
    if (::fstat(f.fd, &st) != 0)
        throw ReadError(path, "", std::string("cannot stat: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        throw ReadError(path, "", "is a folder: expected a recording file (C3D, CSV/TSV, HDF5)");
    if (!S_ISREG(st.st_mode))
        throw ReadError(path, "", "not a regular file (a pipe, device or socket): expected a recording file");
    size = static_cast<std::size_t>(st.st_size);
    // Back to blocking reads (a regular file never blocks anyway).
    const int flags = ::fcntl(f.fd, F_GETFL);
    if (flags >= 0) ::fcntl(f.fd, F_SETFL, flags & ~O_NONBLOCK);
    return f;
}

std::string readUpTo(const Fd& f, const std::string& path, std::size_t n) {
    std::string out(n, '\0');
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::read(f.fd, out.data() + got, n - got);
        if (r < 0 && errno == EINTR) continue;
        if (r < 0)
            throw ReadError(path, "byte " + std::to_string(got),
                            std::string("read error (") + std::strerror(errno) + ")");
        if (r == 0) break;
        got += static_cast<std::size_t>(r);
    }
    out.resize(got);
    return out;
}

}  // namespace

void registerReader(ReaderEntry e) {
    std::lock_guard lock(registryMutex());
    auto& r = registry();
    auto it = std::find_if(r.begin(), r.end(), [&](const ReaderEntry& x) { return x.name == e.name; });
    if (it != r.end())
        *it = std::move(e);
    else
        r.insert(r.begin(), std::move(e));  // specific (binary) formats are sniffed before text
}

std::vector<std::string> readerNames() {
    std::lock_guard lock(registryMutex());
    std::vector<std::string> n;
    for (const auto& e : registry()) n.push_back(e.name);
    return n;
}

bool looksHdf5(std::string_view head) {
    for (std::size_t off : {0, 512, 1024, 2048})
        if (head.size() >= off + 8 && head.compare(off, 8, std::string_view("\x89HDF\r\n\x1a\n", 8)) == 0)
            return true;
    return false;
}

std::string readFileBytes(const std::string& path, std::size_t maxBytes) {
    std::size_t size = 0;
    const Fd f = openRegular(path, size);
    if (size > maxBytes)
        throw ReadError(path, "",
                        "file too large: " + std::to_string(size) + " bytes, at most " +
                            std::to_string(maxBytes) + " are read");
    return readUpTo(f, path, size);
}

std::string readFileHead(const std::string& path, std::size_t n) {
    std::size_t size = 0;
    const Fd f = openRegular(path, size);
    return readUpTo(f, path, std::min(n, size));
}

Recording readRecording(const std::string& path, const ReadOptions& opt) {
    std::vector<ReaderEntry> entries;
    {
        std::lock_guard lock(registryMutex());
        entries = registry();
    }
    // A folder is one phone export (the only format that is a folder).
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec) && (opt.format == "auto" || opt.format == "phone"))
        return readPhoneExport(path, opt);
    // Every reader gets a regular file (a FIFO would block HDF5's or a stream's open).
    const std::string head = readFileHead(path, 4096);
    if (opt.format != "auto") {
        for (const auto& e : entries)
            if (e.name == opt.format) return e.read(path, opt);
        std::string names;
        for (const auto& e : entries) names += "|" + e.name;
        throw ReadError(path, "", "unknown --format '" + opt.format + "': expected auto" + names);
    }
    if (head.empty()) throw ReadError(path, "offset 0", "the file is empty");
    for (const auto& e : entries)
        if (e.sniff(path, head)) return e.read(path, opt);
    throw ReadError(path, "offset 0",
                    "unrecognised format: expected one of the supported inputs (see --help)");
}

}  // namespace swaylab
