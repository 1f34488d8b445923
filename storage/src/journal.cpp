#include "swaylab/storage/journal.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <zlib.h>
#include <QJsonDocument>
#include <QJsonObject>
#include <array>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>

#include <deque>
#include <fstream>
#include <mutex>
#include <thread>

#include "swaylab/devices/reader.h"

namespace swaylab {

std::uint32_t crc32(const void* data, std::size_t n) {
    return static_cast<std::uint32_t>(::crc32_z(0, static_cast<const Bytef*>(data), n));
}

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

template <class T>
void put(std::string& s, T v) {
    s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void putSeries(std::string& s, const Series& x) {
    s.append(reinterpret_cast<const char*>(x.data()), x.size() * sizeof(double));
}

void writeAll(int fd, const std::string& path, const char* d, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, d, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            throw StorageError(path + ": journal write failed: " + std::strerror(errno) +
                               (errno == ENOSPC || errno == EFBIG ? " (disk full)" : ""));
        }
        d += w;
        n -= static_cast<std::size_t>(w);
    }
}

}  // namespace

JournalWriter::JournalWriter(const std::string& path, const Recording& layout, const TrialInfo& info,
                             double flushSeconds)
    : path_(path), flushSeconds_(flushSeconds) {
    // Created as <path>.new, locked, given its header and only then renamed: a study opened meanwhile
    // (another process, or another Study in this one) never sees an unlocked or header-less journal.
    // The lock (flock) is held while recording, so recovery leaves a live journal alone; the kernel
    // releases it when this process dies, and the next open recovers what the journal holds.
    if (::access(path.c_str(), F_OK) == 0)
        throw StorageError(path + ": cannot create the journal: it exists");
    const std::string tmp = path + ".new";
    fd_ = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
    if (fd_ < 0) throw StorageError(path + ": cannot create the journal: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd_);
        ::unlink(tmp.c_str());
        throw StorageError(path + ": cannot lock the journal: " + why);
    }
    QJsonObject h;
    h["uuid"] = QString::fromStdString(info.uuid);
    h["patient_id"] = QString::fromStdString(info.patient_id);
    h["protocol"] = QString::fromStdString(info.protocol);
    h["condition"] = QString::fromStdString(info.condition);
    h["repetition"] = info.repetition;
    h["device"] = QString::fromStdString(info.device);
    h["recorded_utc"] = QString::fromStdString(info.recorded_utc);
    h["examiner"] = QString::fromStdString(info.examiner);
    h["fs"] = layout.fs;
    h["imu_fs"] = layout.imu ? layout.imu->fs : 0.0;
    if (layout.subject.height_m) h["height_m"] = *layout.subject.height_m;
    if (layout.subject.mass_kg) h["mass_kg"] = *layout.subject.mass_kg;
    const PlateGeometry g = layout.geometry.empty() ? PlateGeometry{} : layout.geometry.front();
    h["origin_ap"] = g.surface_from_origin_ap;
    h["origin_ml"] = g.surface_from_origin_ml;
    h["origin_down"] = g.surface_from_origin_down;
    if (layout.load_cells) {
        h["cells_width_ml"] = layout.load_cells->width_ml;
        h["cells_length_ap"] = layout.load_cells->length_ap;
    }
    const QByteArray json = QJsonDocument(h).toJson(QJsonDocument::Compact);
    std::string head = "SWJOURN1";
    put<std::uint32_t>(head, static_cast<std::uint32_t>(json.size()));
    head.append(json.constData(), static_cast<std::size_t>(json.size()));
    try {
        writeAll(fd_, tmp, head.data(), head.size());
    } catch (...) {
        ::close(fd_);
        ::unlink(tmp.c_str());
        throw;
    }
    bytes_ = head.size();
    ::fdatasync(fd_);
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd_);
        ::unlink(tmp.c_str());
        throw StorageError(path + ": cannot create the journal: " + why);
    }
    lastFlush_ = now();
}

JournalWriter::~JournalWriter() {
    if (fd_ >= 0) {
        try {
            flush();
        } catch (...) {
        }
        ::close(fd_);
    }
}

void JournalWriter::append(const SampleBlock& b) {
    std::string payload;
    put<std::uint64_t>(payload, b.sequence);
    const Recording& d = b.data;
    if (!d.plates.empty() && d.plates[0].size() > 0) {
        const auto& p = d.plates[0];
        put<std::uint8_t>(payload, 1);
        put<std::uint32_t>(payload, static_cast<std::uint32_t>(p.size()));
        for (const Series* s : {&p.fx, &p.fy, &p.fz, &p.mx, &p.my, &p.mz}) putSeries(payload, *s);
    }
    if (d.load_cells && d.load_cells->size() > 0) {
        const auto& c = *d.load_cells;
        put<std::uint8_t>(payload, 2);
        put<std::uint32_t>(payload, static_cast<std::uint32_t>(c.size()));
        for (const Series* s : {&c.tl, &c.tr, &c.bl, &c.br}) putSeries(payload, *s);
    }
    if (d.imu && d.imu->size() > 0 && d.imu->hasGyro()) {
        const auto& m = *d.imu;
        put<std::uint8_t>(payload, 3);
        put<std::uint32_t>(payload, static_cast<std::uint32_t>(m.size()));
        for (const Series* s : {&m.acc_ap, &m.acc_ml, &m.acc_v, &m.gyro_ap, &m.gyro_ml, &m.gyro_v})
            putSeries(payload, *s);
    }
    put<std::uint32_t>(buffer_, 0x314B4C42u);  // "BLK1"
    put<std::uint32_t>(buffer_, static_cast<std::uint32_t>(payload.size()));
    put<std::uint32_t>(buffer_, crc32(payload.data(), payload.size()));
    buffer_ += payload;
    if (now() - lastFlush_ >= flushSeconds_) flush();
}

void JournalWriter::flush() {
    if (fd_ < 0) return;
    if (!buffer_.empty()) {
        writeAll(fd_, path_, buffer_.data(), buffer_.size());
        bytes_ += buffer_.size();
        buffer_.clear();
    }
    if (::fdatasync(fd_) != 0 && errno != EINVAL)
        throw StorageError(path_ + ": journal fdatasync failed: " + std::strerror(errno));
    lastFlush_ = now();
}

struct AsyncJournal::State {
    std::mutex m;
    std::condition_variable cv;
    std::deque<SampleBlock> queue;
    bool closing = false;
    std::string error;
    std::thread worker;
};

AsyncJournal::AsyncJournal(const std::string& path, const Recording& layout, const TrialInfo& info,
                           double flushSeconds)
    : path_(path), s_(std::make_unique<State>()) {
    State* st = s_.get();
    // The journal is created in the worker too (its header is fdatasync'd).
    st->worker = std::thread([st, path, layout, info, flushSeconds] {
        std::unique_ptr<JournalWriter> w;
        try {
            w = std::make_unique<JournalWriter>(path, layout, info, flushSeconds);
        } catch (const std::exception& e) {
            std::lock_guard g(st->m);
            st->error = e.what();
        }
        std::unique_lock g(st->m);
        for (;;) {
            st->cv.wait_for(g, std::chrono::duration<double>(flushSeconds),
                            [st] { return st->closing || !st->queue.empty(); });
            std::deque<SampleBlock> batch;
            batch.swap(st->queue);
            const bool closing = st->closing;
            g.unlock();
            try {
                if (w) {
                    // append() syncs once flushSeconds have passed since the last sync (so ≤ ~4
                    // fdatasync/s while data flows, not one per GUI drain); a quiet spell or the end
                    // syncs the rest.
                    for (const auto& b : batch) w->append(b);
                    if (closing || batch.empty()) w->flush();
                }
            } catch (const std::exception& e) {
                std::lock_guard e2(st->m);
                if (st->error.empty()) st->error = e.what();
                w.reset();  // stop writing; what is on disk stays recoverable
            }
            g.lock();
            if (closing && st->queue.empty()) break;
        }
    });
}

AsyncJournal::~AsyncJournal() {
    if (!s_) return;
    {
        std::lock_guard g(s_->m);
        s_->closing = true;
    }
    s_->cv.notify_one();
    if (s_->worker.joinable()) s_->worker.join();
}

void AsyncJournal::push(SampleBlock b) {
    {
        std::lock_guard g(s_->m);
        s_->queue.push_back(std::move(b));
    }
    s_->cv.notify_one();
}

void AsyncJournal::remove() {
    {
        std::lock_guard g(s_->m);
        s_->closing = true;
    }
    s_->cv.notify_one();
    if (s_->worker.joinable()) s_->worker.join();
    ::unlink(path_.c_str());
}

std::string AsyncJournal::error() const {
    std::lock_guard g(s_->m);
    return s_->error;
}

RecoveredJournal readJournal(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ReadError(path, "", "cannot open the journal");
    const std::string b((std::istreambuf_iterator<char>(in)), {});
    if (b.size() < 12 || b.compare(0, 8, "SWJOURN1") != 0)
        throw ReadError(path, "offset 0", "not a SwayLab journal (expected SWJOURN1)");
    std::uint32_t hlen;
    std::memcpy(&hlen, b.data() + 8, 4);
    if (hlen > b.size() - 12) throw ReadError(path, "offset 8", "journal header truncated");
    const QJsonObject h =
        QJsonDocument::fromJson(QByteArray(b.data() + 12, static_cast<qsizetype>(hlen))).object();
    if (h.isEmpty()) throw ReadError(path, "offset 12", "journal header is not JSON");
    RecoveredJournal r;
    r.info.uuid = h["uuid"].toString().toStdString();
    r.info.patient_id = h["patient_id"].toString().toStdString();
    r.info.protocol = h["protocol"].toString().toStdString();
    r.info.condition = h["condition"].toString().toStdString();
    r.info.repetition = h["repetition"].toInt(1);
    r.info.device = h["device"].toString().toStdString();
    r.info.recorded_utc = h["recorded_utc"].toString().toStdString();
    r.info.examiner = h["examiner"].toString().toStdString();
    r.info.status = "recovered";
    Recording& rec = r.recording;
    rec.fs = h["fs"].toDouble();
    rec.condition = r.info.condition;
    if (h.contains("height_m")) rec.subject.height_m = h["height_m"].toDouble();
    if (h.contains("mass_kg")) rec.subject.mass_kg = h["mass_kg"].toDouble();
    PlateGeometry g;
    g.surface_from_origin_ap = h["origin_ap"].toDouble();
    g.surface_from_origin_ml = h["origin_ml"].toDouble();
    g.surface_from_origin_down = h["origin_down"].toDouble();
    rec.metadata["source"] = "journal recovery";
    std::size_t pos = 12 + hlen;
    auto read = [&](std::size_t& p, void* to, std::size_t n) {
        if (n > b.size() - p) return false;
        std::memcpy(to, b.data() + p, n);
        p += n;
        return true;
    };
    while (pos < b.size()) {
        std::uint32_t magic = 0, len = 0, crc = 0;
        std::size_t p = pos;
        if (!read(p, &magic, 4) || !read(p, &len, 4) || !read(p, &crc, 4) || magic != 0x314B4C42u ||
            len > b.size() - p || crc32(b.data() + p, len) != crc) {
            r.truncated = true;
            break;
        }
        const std::size_t end = p + len;
        std::uint64_t seq;
        read(p, &seq, 8);
        while (p < end) {
            std::uint8_t id = 0;
            std::uint32_t n = 0;
            if (!read(p, &id, 1) || !read(p, &n, 4)) break;
            const std::size_t ch = id == 1 ? 6 : id == 2 ? 4 : id == 3 ? 6 : 0;
            if (ch == 0 || static_cast<std::size_t>(n) * ch * 8 > end - p) {
                r.truncated = true;
                break;
            }
            std::vector<Series> s(ch, Series(n));
            for (auto& x : s) read(p, x.data(), n * 8);
            auto app = [](Series& to, const Series& from) { to.insert(to.end(), from.begin(), from.end()); };
            if (id == 1) {
                if (rec.plates.empty()) {
                    rec.plates.resize(1);
                    rec.geometry = {g};
                }
                auto& pl = rec.plates[0];
                app(pl.fx, s[0]), app(pl.fy, s[1]), app(pl.fz, s[2]), app(pl.mx, s[3]), app(pl.my, s[4]),
                    app(pl.mz, s[5]);
            } else if (id == 2) {
                if (!rec.load_cells) {
                    rec.load_cells = LoadCells{};
                    rec.load_cells->width_ml = h["cells_width_ml"].toDouble(0.433);
                    rec.load_cells->length_ap = h["cells_length_ap"].toDouble(0.238);
                }
                auto& c = *rec.load_cells;
                app(c.tl, s[0]), app(c.tr, s[1]), app(c.bl, s[2]), app(c.br, s[3]);
            } else {
                if (!rec.imu) {
                    rec.imu = ImuData{};
                    rec.imu->fs = h["imu_fs"].toDouble();
                }
                auto& m = *rec.imu;
                app(m.acc_ap, s[0]), app(m.acc_ml, s[1]), app(m.acc_v, s[2]);
                app(m.gyro_ap, s[3]), app(m.gyro_ml, s[4]), app(m.gyro_v, s[5]);
            }
        }
        if (r.truncated) break;
        ++r.blocks;
        pos = end;
    }
    rec.time.resize(rec.samples());
    for (std::size_t i = 0; i < rec.time.size(); ++i) rec.time[i] = static_cast<double>(i) / rec.fs;
    return r;
}

}  // namespace swaylab
