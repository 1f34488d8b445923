#pragma once
// Nintendo Wii Balance Board through Linux evdev (hid-wiimote driver): the four load cells are the
// absolute axes ABS_HAT0X (top-right), ABS_HAT0Y (bottom-right), ABS_HAT1X (top-left), ABS_HAT1Y
// (bottom-left), in units of 10 g; a sample ends with SYN_REPORT. Sensor spacing 433 mm (ml) by
// 238 mm (ap) (Leach et al. 2014, Sensors 14:18244). Per-cell tare and gain; device time from the
// event time stamps. Reads any file of `struct input_event` records (a device node or a pipe).
#include <QSocketNotifier>
#include <QTimer>
#include <array>
#include <atomic>

#include "swaylab/devices/device.h"

namespace swaylab {

struct BalanceBoardInfo {
    std::string path;  // /dev/input/eventN
    std::string name;
};
/// Finds hid-wiimote balance boards under /sys/class/input (empty when none).
std::vector<BalanceBoardInfo> discoverBalanceBoards(const std::string& sysRoot = "/sys/class/input");

class WbbDevice : public Device {
    Q_OBJECT
  public:
    explicit WbbDevice(const QString& path);
    DeviceDescriptor descriptor() const override;
    /// Per-cell gains (TL, TR, BL, BR), applied after the tare; 1 by default.
    void setGains(const std::array<double, 4>& g) { gains_ = g; }
    std::uint64_t samples() const { return samples_.load(); }

  public slots:
    void prepare() override;
    void start() override;
    void stop() override;
    void release() override;
    void tare() override;

  private:
    void onReadable();
    void flushBlock();
    void fail(const QString& why);
    QString path_;
    int fd_ = -1;
    QSocketNotifier* notifier_ = nullptr;
    QTimer* flushTimer_ = nullptr;
    QByteArray pending_;
    std::array<double, 4> cell_{0, 0, 0, 0};  // TL TR BL BR [N], latest values
    std::array<double, 4> tare_{0, 0, 0, 0}, tareAcc_{0, 0, 0, 0};
    std::array<double, 4> gains_{1, 1, 1, 1};
    int tareLeft_ = 0, tareN_ = 0;
    double t0_ = -1;
    Recording block_;
    std::atomic<std::uint64_t> samples_{0};
};

}  // namespace swaylab
