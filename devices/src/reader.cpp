#include "swaylab/devices/reader.h"

#include "swaylab/devices/c3d_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <algorithm>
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
                     readDelimitedText,
                     [](const std::string& path, const ReadOptions& opt,
                        std::size_t size) -> std::unique_ptr<BlockParser> {
                         return std::make_unique<DelimitedTextParser>(path, opt, size);
                     }});
        v.insert(v.begin(),
                 ReaderEntry{"c3d",
                             "C3D (c3d.org) with force platforms of types 1–4",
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
                             readC3d,
                             {}});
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

bool looksHdf5(std::string_view head) {
    for (std::size_t off : {0, 512, 1024, 2048})
        if (head.size() >= off + 8 && head.compare(off, 8, std::string_view("\x89HDF\r\n\x1a\n", 8)) == 0)
            return true;
    return false;
}

std::vector<std::string> readerNames() {
    std::lock_guard lock(registryMutex());
    std::vector<std::string> n;
    for (const auto& e : registry()) n.push_back(e.name);
    return n;
}

namespace {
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
    throw ReadError(path, "offset 0",
                    "unrecognised format: expected one of the supported inputs (see --help)");
}
}  // namespace

Recording readRecording(const std::string& path, const ReadOptions& opt) {
    FileBuffer buffer;
    bool all = false;
    return readRecording(path, opt, buffer, nullptr, all);
}

Recording readRecording(const std::string& path, const ReadOptions& opt, FileBuffer& buffer,
                        const std::function<void(std::string_view)>& onBytes, bool& sawAllBytes) {
    sawAllBytes = false;
    const std::vector<ReaderEntry> entries = entriesNow();
    struct Fd {
        int fd;
        ~Fd() {
            if (fd >= 0) ::close(fd);
        }
    } f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (f.fd < 0) throw ReadError(path, "", "cannot open the file (missing or not readable)");
    std::size_t size = 0;  // 0: unknown (a pipe)
    {
        struct stat st {};
        const bool known = ::fstat(f.fd, &st) == 0;
        if (known && S_ISDIR(st.st_mode))
            throw ReadError(path, "", "is a folder: expected a recording file (C3D, CSV/TSV, HDF5)");
        if (known && S_ISREG(st.st_mode)) {
            size = static_cast<std::size_t>(st.st_size);
            if (size > opt.max_bytes)
                throw ReadError(path, "", "file too large (" + std::to_string(size) + " bytes)");
        }
    }
    std::size_t filled = 0, total = 0;
    bool eof = false;
    // Reads until the buffer is full or the input ends.
    auto fill = [&] {
        while (filled < buffer.capacity() && !eof) {
            const ssize_t n = ::read(f.fd, buffer.data() + filled, buffer.capacity() - filled);
            if (n < 0 && errno == EINTR) continue;
            if (n < 0)
                throw ReadError(path, "byte " + std::to_string(total),
                                std::string("read error (") + std::strerror(errno) + ")");
            if (n == 0) {
                eof = true;
                break;
            }
            filled += static_cast<std::size_t>(n);
            total += static_cast<std::size_t>(n);
            if (total > opt.max_bytes)
                throw ReadError(path, "",
                                "input too large (more than " + std::to_string(opt.max_bytes) + " bytes)");
        }
    };
    buffer.reserve(FileBuffer::kBlock);
    fill();
    const std::size_t head = std::min<std::size_t>(filled, 4096);
    const ReaderEntry& e = pickReader(entries, path, opt, std::string(buffer.data(), head));
    if (!e.blocks) return e.read(path, opt);
    const std::unique_ptr<BlockParser> parser = e.blocks(path, opt, size);
    if (onBytes) onBytes({buffer.data(), filled});
    for (;;) {
        const std::size_t used = parser->feed({buffer.data(), filled}, eof);
        if (eof) break;
        std::memmove(buffer.data(), buffer.data() + used, filled - used);
        filled -= used;
        if (filled == buffer.capacity()) buffer.reserve(2 * buffer.capacity());  // a line longer than a block
        const std::size_t before = filled;
        fill();
        if (onBytes && filled > before) onBytes({buffer.data() + before, filled - before});
    }
    sawAllBytes = true;
    return parser->finish();
}

FileBuffer::~FileBuffer() {
    std::free(data_);
}

void FileBuffer::reserve(std::size_t n) {
    if (n <= capacity_) return;
    void* p = std::realloc(data_, n);
    if (!p) throw std::bad_alloc();
    data_ = static_cast<char*>(p);
    capacity_ = n;
}

}  // namespace swaylab
