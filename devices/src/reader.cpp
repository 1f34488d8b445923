#include "swaylab/devices/reader.h"

#include "swaylab/devices/c3d_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include <algorithm>
#include <fstream>
#include <mutex>

namespace swaylab {
namespace {
std::mutex& registryMutex() {
    static std::mutex m;
    return m;
}
std::vector<ReaderEntry>& registry() {
    static std::vector<ReaderEntry> r = [] {
        std::vector<ReaderEntry> v;
        v.push_back({"text", "delimited text with a header row (CSV, TSV, BDS/AMTI layouts, IMU CSV)",
                     [](const std::string&, const std::string& head) {
                         // Printable text with at least one delimiter in the first line.
                         const auto nl = head.find('\n');
                         const std::string first = head.substr(0, nl);
                         if (first.find_first_of(",;\t ") == std::string::npos) return false;
                         return std::all_of(head.begin(), head.end(), [](char c) {
                             const auto u = static_cast<unsigned char>(c);
                             return u >= 0x20 || c == '\n' || c == '\r' || c == '\t' || u >= 0x80;
                         });
                     },
                     readDelimitedText, parseDelimitedTextView});
        v.insert(v.begin(),
                 ReaderEntry{"c3d", "C3D (c3d.org) with force platforms of types 1–4",
                             [](const std::string& path, const std::string& head) {
                                 const bool ext =
                                     path.size() > 4 && (path.substr(path.size() - 4) == ".c3d" ||
                                                         path.substr(path.size() - 4) == ".C3D");
                                 // Byte 0: parameter-block pointer (a small number, never
                                 // printable text); byte 1: the C3D key 0x50.
                                 const auto b0 = static_cast<unsigned char>(head.size() ? head[0] : 0);
                                 return head.size() >= 2 && static_cast<unsigned char>(head[1]) == 0x50 &&
                                        b0 >= 2 && b0 < 0x20 && (ext || head.size() >= 512);
                             },
                             readC3d, {}});
        return v;
    }();
    return r;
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

namespace {
void refuseFolder(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
        throw ReadError(path, "", "is a folder: expected a recording file (C3D, CSV/TSV, HDF5)");
}
std::vector<ReaderEntry> entriesNow() {
    std::lock_guard lock(registryMutex());
    return registry();
}
// The reader for `path`: the --format one, else the first whose sniff accepts the first bytes.
const ReaderEntry& pickReader(const std::vector<ReaderEntry>& entries, const std::string& path,
                              const ReadOptions& opt, const std::string& head) {
    if (opt.format != "auto") {
        for (const auto& e : entries)
            if (e.name == opt.format) return e;
        std::string names;
        for (const auto& e : entries) names += (names.empty() ? "" : "|") + e.name;
        throw ReadError(path, "", "unknown --format '" + opt.format + "': expected auto|" + names);
    }
    if (head.empty()) throw ReadError(path, "offset 0", "the file is empty");
    for (const auto& e : entries)
        if (e.sniff(path, head)) return e;
    throw ReadError(path, "offset 0", "unrecognised format: expected one of the supported inputs (see --help)");
}
}  // namespace

Recording readRecording(const std::string& path, const ReadOptions& opt) {
    refuseFolder(path);
    const std::vector<ReaderEntry> entries = entriesNow();
    std::string head;
    if (opt.format == "auto") {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw ReadError(path, "", "cannot open the file (missing or not readable)");
        head.assign(4096, '\0');
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(in.gcount()));
    }
    return pickReader(entries, path, opt, head).read(path, opt);
}

Recording readRecording(const std::string& path, const ReadOptions& opt, FileBuffer& buffer,
                        std::string_view& bytes) {
    bytes = {};
    refuseFolder(path);
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode) ||
        static_cast<std::size_t>(st.st_size) > opt.max_bytes)
        return readRecording(path, opt);  // streams, missing and oversized files: as before
    const std::vector<ReaderEntry> entries = entriesNow();
    const std::string_view all = buffer.read(path, opt.max_bytes);
    const ReaderEntry& e = pickReader(entries, path, opt, std::string(all.substr(0, 4096)));
    if (!e.parse) return e.read(path, opt);
    bytes = all;
    return e.parse(all, path, opt);
}

FileBuffer::~FileBuffer() {
    std::free(data_);
}

std::string_view FileBuffer::read(const std::string& path, std::size_t maxBytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw ReadError(path, "", "cannot open the file (missing or not readable)");
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw ReadError(path, "", "not a regular file");
    }
    const auto size = static_cast<std::size_t>(st.st_size);
    if (size > maxBytes) {
        ::close(fd);
        throw ReadError(path, "", "file too large (" + std::to_string(size) + " bytes)");
    }
    if (size + 1 > capacity_) {
        std::free(data_);
        data_ = nullptr;
        const std::size_t page = 4096, cap = (size + 1 + (size >> 2) + page - 1) / page * page;
        void* p = std::malloc(cap);
        if (!p) {
            ::close(fd);
            capacity_ = 0;
            throw ReadError(path, "", "out of memory reading " + std::to_string(size) + " bytes");
        }
        data_ = static_cast<char*>(p);
        capacity_ = cap;
    }
    std::size_t got = 0;
    while (got < size) {
        const ssize_t n = ::read(fd, data_ + got, size - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got += static_cast<std::size_t>(n);
    }
    ::close(fd);
    if (got != size)
        throw ReadError(path, "byte " + std::to_string(got),
                        "could not read the whole file (" + std::to_string(size) + " bytes expected)");
    return {data_, size};
}

}  // namespace swaylab
