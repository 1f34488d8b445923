#include "swaylab/devices/wbb_device.h"

#include "swaylab/devices/clock.h"

#include <fcntl.h>
#include <linux/input.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace swaylab {

namespace {
constexpr double kUnitN = 0.01 * 9.80665;  // one driver unit = 10 g
}

std::vector<BalanceBoardInfo> discoverBalanceBoards(const std::string& sysRoot) {
    std::vector<BalanceBoardInfo> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(sysRoot, ec)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("event", 0) != 0) continue;
        std::ifstream f(e.path() / "device" / "name");
        std::string name;
        std::getline(f, name);
        if (name.find("Balance Board") != std::string::npos) out.push_back({"/dev/input/" + n, name});
    }
    return out;
}

WbbDevice::WbbDevice(const QString& path) : path_(path) {}

DeviceDescriptor WbbDevice::descriptor() const {
    DeviceDescriptor d;
    d.id = "wbb:" + path_.toStdString();
    d.vendor = "Nintendo";
    d.model = "Wii Balance Board (hid-wiimote)";
    d.plate_rate_hz = 100;  // nominal; the recording keeps the event time stamps
    for (const char* c : {"tl", "tr", "bl", "br"}) d.channels.push_back({c, "N", "v", "load_cells"});
    return d;
}

void WbbDevice::fail(const QString& why) {
    flushBlock();  // everything received so far is kept
    if (flushTimer_) flushTimer_->stop();
    if (notifier_) notifier_->setEnabled(false);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    setState(DeviceState::Error,
             QStringLiteral("%1: %2 after %3 samples").arg(path_, why).arg(samples_.load()));
}

void WbbDevice::prepare() {
    if (fd_ < 0) {
        fd_ = ::open(path_.toLocal8Bit().constData(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd_ < 0) {
            setState(DeviceState::Error,
                     QStringLiteral("%1: cannot open: %2 (is hid-wiimote loaded and the board paired?)")
                         .arg(path_, QString::fromLocal8Bit(std::strerror(errno))));
            return;
        }
        notifier_ = new QSocketNotifier(fd_, QSocketNotifier::Read, this);
        notifier_->setEnabled(false);
        connect(notifier_, &QSocketNotifier::activated, this, &WbbDevice::onReadable);
        flushTimer_ = new QTimer(this);
        connect(flushTimer_, &QTimer::timeout, this, &WbbDevice::flushBlock);
    }
    setState(DeviceState::Prepared);
}

void WbbDevice::start() {
    if (fd_ < 0) prepare();
    if (state() == DeviceState::Error) return;
    notifier_->setEnabled(true);
    flushTimer_->start(20);
    setState(DeviceState::Running);
}

void WbbDevice::stop() {
    if (notifier_) notifier_->setEnabled(false);
    if (flushTimer_) flushTimer_->stop();
    flushBlock();
    if (state() == DeviceState::Running) setState(DeviceState::Stopped);
}

void WbbDevice::release() {
    stop();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    setState(DeviceState::Released);
}

void WbbDevice::tare() {
    tareLeft_ = 100;  // about one second of samples with the board empty
    tareN_ = 0;
    tareAcc_ = {0, 0, 0, 0};
    emit problem(QStringLiteral("taring: keep the board empty for one second"));
}

void WbbDevice::onReadable() {
    char buf[sizeof(input_event) * 64];
    const ssize_t r = ::read(fd_, buf, sizeof buf);
    if (r == 0) return fail(QStringLiteral("the device closed (board switched off or disconnected)"));
    if (r < 0) {
        if (errno == EAGAIN || errno == EINTR) return;
        return fail(QStringLiteral("read error: %1").arg(QString::fromLocal8Bit(std::strerror(errno))));
    }
    pending_.append(buf, static_cast<int>(r));
    const auto sz = static_cast<qsizetype>(sizeof(input_event));
    qsizetype used = 0;
    for (; used + sz <= pending_.size(); used += sz) {
        input_event ev;
        std::memcpy(&ev, pending_.constData() + used, sizeof ev);
        if (ev.type == EV_ABS) {
            const double v = ev.value * kUnitN;
            switch (ev.code) {
                case ABS_HAT1X:
                    cell_[0] = v;
                    break;  // top-left
                case ABS_HAT0X:
                    cell_[1] = v;
                    break;  // top-right
                case ABS_HAT1Y:
                    cell_[2] = v;
                    break;  // bottom-left
                case ABS_HAT0Y:
                    cell_[3] = v;
                    break;  // bottom-right
                default:
                    break;
            }
        } else if (ev.type == EV_SYN && ev.code == SYN_REPORT) {
            const double t =
                static_cast<double>(ev.input_event_sec) + 1e-6 * static_cast<double>(ev.input_event_usec);
            if (t0_ < 0) t0_ = t;
            if (tareLeft_ > 0) {
                for (int k = 0; k < 4; ++k)
                    tareAcc_[static_cast<std::size_t>(k)] += cell_[static_cast<std::size_t>(k)];
                ++tareN_;
                if (--tareLeft_ == 0) {
                    for (int k = 0; k < 4; ++k)
                        tare_[static_cast<std::size_t>(k)] = tareAcc_[static_cast<std::size_t>(k)] / tareN_;
                    emit problem(QStringLiteral("%1: tared").arg(path_));
                }
            }
            std::array<double, 4> c;
            for (std::size_t k = 0; k < 4; ++k) c[k] = (cell_[k] - tare_[k]) * gains_[k];
            if (!block_.load_cells) {
                block_.load_cells = LoadCells{};  // WBB geometry by default (433 × 238 mm)
                block_.fs = 100;
                block_.metadata["source"] = "wbb:" + path_.toStdString();
                // The kernel stamps input events on CLOCK_REALTIME (none other is asked for): the
                // recording's clock zero in Unix time, for an IMU recorded apart (clock.h).
                setClockEpoch(block_, t0_);
            }
            block_.time.push_back(t - t0_);
            block_.load_cells->tl.push_back(c[0]);
            block_.load_cells->tr.push_back(c[1]);
            block_.load_cells->bl.push_back(c[2]);
            block_.load_cells->br.push_back(c[3]);
            samples_.fetch_add(1);
        }
    }
    pending_.remove(0, used);
}

void WbbDevice::flushBlock() {
    deliverOpenBlock(block_);
}

}  // namespace swaylab
