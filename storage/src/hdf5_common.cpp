#include "hdf5_common.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <new>
#include <string_view>
#include <thread>

#include "swaylab/devices/reader.h"
#include "swaylab/storage/results_json.h"

namespace swaylab::h5 {

std::recursive_mutex& lock() {
    static std::recursive_mutex m;
    return m;
}

void quiet() {
    static std::once_flag once;
    std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

namespace {

// "\nSWAYLAB-SEAL sha256 " + 64 hex digits + "\n"; the second seal says "SWAYLAB-SEAL2".
constexpr std::string_view kMagic = "\nSWAYLAB-SEAL sha256 ";
constexpr std::string_view kMagic2 = "\nSWAYLAB-SEAL2 sha256 ";

std::string digestOf(std::string_view bytes) {
    return sha256Hex(bytes);
}

hid_t openImage(const std::string& image, const std::string& path) {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_core(fapl, 1 << 20, 0);
    // HDF5 copies the image: our string may go once the file is open.
    if (H5Pset_file_image(fapl, const_cast<char*>(image.data()), image.size()) < 0)
        throw ReadError(path, "offset 0", "cannot hand the file to HDF5");
    // (The core driver refuses an image under the name of a file that exists: a name of its own.)
    const std::string name = "memory image of " + path;
    const hid_t f = H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl);
    if (f < 0) throw ReadError(path, "offset 0", "not a readable HDF5 file");
    return f;
}

// Parses the image in a child process: `check` must return there within the time limit, in the
// memory limit, without crashing. The child's ReadError comes back as the parent's.
void checkInChild(const std::string& path, const std::string& image,
                  const std::function<void(hid_t)>& check) {
    int pipeFd[2];
    if (::pipe(pipeFd) != 0) throw ReadError(path, "", "cannot check the file (no pipe)");
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(pipeFd[0]);
        ::close(pipeFd[1]);
        throw ReadError(path, "", "cannot check the file (no child process)");
    }
    if (pid == 0) {  // the child: no return from here
        ::close(pipeFd[0]);
        // At most 2 GiB more memory than the parent's, 20 s of CPU.
        rlimit mem{};
        long pages = 0;
        if (FILE* f = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
            std::fclose(f);
        }
        mem.rlim_cur = mem.rlim_max =
            static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE)) + (rlim_t{2} << 30);
        ::setrlimit(RLIMIT_AS, &mem);
        rlimit cpu{20, 20};
        ::setrlimit(RLIMIT_CPU, &cpu);
        int code = 0;
        std::string message;
        try {
            const hid_t f = openImage(image, path);
            check(f);
            H5Fclose(f);
        } catch (const ReadError& e) {
            message = e.what();
            code = 1;
        } catch (const std::bad_alloc&) {
            code = 2;
        } catch (...) {
            code = 3;
        }
        if (!message.empty()) (void)!::write(pipeFd[1], message.data(), message.size());
        ::_exit(code);
    }
    ::close(pipeFd[1]);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    pid_t done = 0;
    while ((done = ::waitpid(pid, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    if (done == 0) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, &status, 0);
    }
    std::string message;
    char buf[512];
    for (ssize_t n; (n = ::read(pipeFd[0], buf, sizeof buf)) > 0;)
        message.append(buf, static_cast<std::size_t>(n));
    ::close(pipeFd[0]);
    if (done == 0) throw ReadError(path, "", "damaged HDF5 file: reading it did not finish within 30 s");
    if (WIFSIGNALED(status))
        throw ReadError(
            path, "",
            "damaged HDF5 file: reading it failed (" + std::string(strsignal(WTERMSIG(status))) + ")");
    switch (WEXITSTATUS(status)) {
        case 0:
            return;
        case 1: {  // the child's ReadError, without its file name (the same as ours)
            std::string rest = message.rfind(path + ":", 0) == 0 ? message.substr(path.size() + 1) : message;
            if (!rest.empty() && rest[0] == ' ') rest.erase(0, 1);
            throw ReadError(path, "", rest);
        }
        case 2:
            throw ReadError(path, "", "damaged HDF5 file: reading it needs more than 2 GiB of memory");
        default:
            throw ReadError(path, "", "damaged HDF5 file: reading it failed");
    }
}

}  // namespace

void seal(std::string& image, bool fixedStrings) {
    const std::string digest = digestOf(image);
    image.append(fixedStrings ? kMagic2 : kMagic).append(digest).append("\n");
}

SafeFile::SafeFile(const std::string& path, std::size_t maxBytes, const std::function<void(hid_t)>& check,
                   bool untrusted) {
    const std::string image = readFileBytes(path, maxBytes);
    size_ = image.size();
    const std::string_view all(image);
    auto sealedWith = [&](std::string_view magic) {
        const std::size_t n = magic.size() + 64 + 1;
        return image.size() > n && all.substr(image.size() - n, magic.size()) == magic;
    };
    const bool second = sealedWith(kMagic2);
    if (second || sealedWith(kMagic)) {
        const std::string_view magic = second ? kMagic2 : kMagic;
        const std::size_t body = image.size() - (magic.size() + 64 + 1);
        const std::string stored(all.substr(body + magic.size(), 64));
        const std::string actual = digestOf(all.substr(0, body));
        if (stored != actual)
            throw ReadError(path, "bytes 0-" + std::to_string(body),
                            "damaged: its content no longer matches the SHA-256 it was written with (" +
                                stored.substr(0, 12) + "…, now " + actual.substr(0, 12) + "…)");
        sealed_ = true;
        fixedStrings_ = second;
        // Variable-length strings come from HDF5's global heap, which a forged seal does not make
        // safe: such a file is parsed in a child first, as an unsealed one.
        if (!second || untrusted) checkInChild(path, image, check);
    } else {
        if (!looksHdf5(std::string_view(image).substr(0, 4096)))
            throw ReadError(path, "offset 0", "not an HDF5 file (no HDF5 signature)");
        checkInChild(path, image, check);
    }
    file_ = openImage(image, path);
}

SafeFile::~SafeFile() {
    if (file_ >= 0) H5Fclose(file_);
}

}  // namespace swaylab::h5
