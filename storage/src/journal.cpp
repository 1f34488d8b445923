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
    if (d.imu && d.imu->size() > 0) {
        const auto& m = *d.imu;
        put<std::uint8_t>(payload, m.hasGyro() ? 3 : 6);
        put<std::uint32_t>(payload, static_cast<std::uint32_t>(m.size()));
        for (const Series* s : {&m.acc_ap, &m.acc_ml, &m.acc_v}) putSeries(payload, *s);
        if (m.hasGyro())
            for (const Series* s : {&m.gyro_ap, &m.gyro_ml, &m.gyro_v}) putSeries(payload, *s);
        if (m.time.size() == m.size()) {  // the IMU's own stamps (another rate, a gap of the link)
            put<std::uint8_t>(payload, 5);
            put<std::uint32_t>(payload, static_cast<std::uint32_t>(m.size()));
            putSeries(payload, m.time);
        }
    }
    if (d.samples() > 0 && d.time.size() == d.samples()) {  // the plate's stamps: a gap stays a gap
        put<std::uint8_t>(payload, 4);
        put<std::uint32_t>(payload, static_cast<std::uint32_t>(d.time.size()));
        putSeries(payload, d.time);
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

std::string RecoveredJournal::lossText() const {
    if (gaps.empty() && !truncated) return {};
    const double fs = recording.fs > 0 ? recording.fs : 1;
    std::string t;
    char buf[200];
    for (const JournalGap& g : gaps) {
        std::snprintf(buf, sizeof buf,
                      "%s%zu damaged byte(s) at %.2f s: %llu block(s), about %zu samples (%.2f s) lost",
                      t.empty() ? "" : "; ", g.bytes, static_cast<double>(g.at_sample) / fs,
                      static_cast<unsigned long long>(g.blocks), g.samples_estimate,
                      static_cast<double>(g.samples_estimate) / fs);
        t += buf;
    }
    if (truncated) {
        std::snprintf(buf, sizeof buf, "%sthe last block was incomplete (%zu byte(s) left out)",
                      t.empty() ? "" : "; ", trailing_bytes);
        t += buf;
    }
    std::snprintf(buf, sizeof buf, "; %zu samples kept", recording.samples());
    return t + buf;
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
    // A block is taken only whole: its magic, its length, its CRC and every group inside it check.
    struct Group {
        std::uint8_t id;
        std::uint32_t n;
        std::size_t at;
    };
    auto u32 = [&](std::size_t p) {
        std::uint32_t v;
        std::memcpy(&v, b.data() + p, 4);
        return v;
    };
    std::vector<Group> groups;
    Series stamps;  // the plate's time stamps, where the blocks carry them
    std::uint64_t seq = 0;
    auto parse = [&](std::size_t at) -> std::size_t {  // the block's end, or 0 if it is not whole
        if (b.size() - at < 12 + 8 || u32(at) != 0x314B4C42u) return 0;
        const std::uint32_t len = u32(at + 4), crc = u32(at + 8);
        const std::size_t p0 = at + 12;
        if (len < 8 || len > b.size() - p0 || crc32(b.data() + p0, len) != crc) return 0;
        const std::size_t end = p0 + len;
        std::memcpy(&seq, b.data() + p0, 8);
        groups.clear();
        for (std::size_t p = p0 + 8; p < end;) {
            if (end - p < 5) return 0;
            const std::uint8_t id = static_cast<std::uint8_t>(b[p]);
            const std::uint32_t n = u32(p + 1);
            const std::size_t ch = id == 1              ? 6
                                   : id == 2            ? 4
                                   : id == 3            ? 6
                                   : id == 4 || id == 5 ? 1
                                   : id == 6            ? 3
                                                        : 0;
            p += 5;
            if (ch == 0 || static_cast<std::size_t>(n) * ch * 8 > end - p) return 0;
            groups.push_back({id, n, p});
            p += static_cast<std::size_t>(n) * ch * 8;
        }
        return end;
    };
    auto append = [&]() {
        auto app = [&](Series& to, std::size_t at, std::uint32_t n) {
            const std::size_t old = to.size();
            to.resize(old + n);
            std::memcpy(to.data() + old, b.data() + at, static_cast<std::size_t>(n) * 8);
        };
        for (const Group& gr : groups) {
            const std::size_t step = static_cast<std::size_t>(gr.n) * 8;
            std::size_t at = gr.at;
            auto next = [&](Series& to) {
                app(to, at, gr.n);
                at += step;
            };
            if (gr.id == 1) {
                if (rec.plates.empty()) {
                    rec.plates.resize(1);
                    rec.geometry = {g};
                }
                auto& pl = rec.plates[0];
                for (Series* x : {&pl.fx, &pl.fy, &pl.fz, &pl.mx, &pl.my, &pl.mz}) next(*x);
            } else if (gr.id == 2) {
                if (!rec.load_cells) {
                    rec.load_cells = LoadCells{};
                    rec.load_cells->width_ml = h["cells_width_ml"].toDouble(0.433);
                    rec.load_cells->length_ap = h["cells_length_ap"].toDouble(0.238);
                }
                auto& c = *rec.load_cells;
                for (Series* x : {&c.tl, &c.tr, &c.bl, &c.br}) next(*x);
            } else if (gr.id == 4) {
                next(stamps);
            } else if (gr.id == 5) {
                if (rec.imu) next(rec.imu->time);
            } else {
                if (!rec.imu) {
                    rec.imu = ImuData{};
                    rec.imu->fs = h["imu_fs"].toDouble();
                }
                auto& m = *rec.imu;
                for (Series* x : {&m.acc_ap, &m.acc_ml, &m.acc_v}) next(*x);
                if (gr.id == 3)
                    for (Series* x : {&m.gyro_ap, &m.gyro_ml, &m.gyro_v}) next(*x);
            }
        }
    };
    // Damage in the middle (a bad sector, a torn write) costs only the blocks it touches: the reader
    // looks for the next whole block after it and goes on, and says what was lost (the sequence
    // numbers count the blocks; their samples are estimated from the first whole block after it).
    std::size_t pos = 12 + hlen, lastSamples = 0;
    std::uint64_t lastSeq = 0;
    bool any = false;
    while (pos < b.size()) {
        std::size_t end = parse(pos);
        if (end == 0) {
            std::size_t q = pos + 1;
            for (; q + 12 <= b.size(); ++q) {
                q = b.find("BLK1", q);
                if (q == std::string::npos) break;
                if ((end = parse(q)) != 0) break;
            }
            if (end == 0) {  // nothing whole after the damage: the last block was being written
                r.truncated = true;
                r.trailing_bytes = b.size() - pos;
                break;
            }
            JournalGap gap;
            gap.at_sample = rec.samples();
            gap.bytes = q - pos;
            gap.blocks = !any ? seq : seq > lastSeq ? seq - lastSeq - 1 : 0;
            r.gaps.push_back(gap);
            pos = q;
        }
        const std::size_t before = rec.samples();
        append();
        lastSamples = rec.samples() - before;
        for (JournalGap& gap : r.gaps)  // blocks lost × the samples of the first whole block after
            if (gap.samples_estimate == 0)
                gap.samples_estimate = static_cast<std::size_t>(gap.blocks) * lastSamples;
        lastSeq = seq;
        any = true;
        ++r.blocks;
        pos = end;
    }
    // The device's own stamps when every block had them; else the time axis keeps each gap's
    // estimated length, so that the analysis flags the jump.
    if (stamps.size() == rec.samples()) {
        rec.time = std::move(stamps);
        if (rec.imu && rec.imu->time.size() != rec.imu->size()) rec.imu->time.clear();
        return r;
    }
    if (rec.imu && rec.imu->time.size() != rec.imu->size()) rec.imu->time.clear();
    rec.time.resize(rec.samples());
    std::size_t shift = 0, gi = 0;
    for (std::size_t i = 0; i < rec.time.size(); ++i) {
        while (gi < r.gaps.size() && r.gaps[gi].at_sample == i) shift += r.gaps[gi++].samples_estimate;
        rec.time[i] = static_cast<double>(i + shift) / rec.fs;
    }
    return r;
}

}  // namespace swaylab
