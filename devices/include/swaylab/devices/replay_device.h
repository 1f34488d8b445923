#pragma once
// Plays a recording (any file the readers support) through the device interface, at real time
// (absolute deadlines) or as fast as possible, so that imported data follows the live path.
#include <QElapsedTimer>
#include <QTimer>

#include "swaylab/devices/device.h"

namespace swaylab {

class ReplayDevice : public Device {
    Q_OBJECT
  public:
    enum class Pacing { RealTime, Fast };
    /// `rec` is the whole recording to play; `speed` multiplies real time (RealTime pacing only).
    ReplayDevice(Recording rec, Pacing pacing, double speed = 1.0, std::string id = "replay");
    DeviceDescriptor descriptor() const override;

  public slots:
    void prepare() override;
    void start() override;
    void stop() override;
    void release() override;
    void tare() override;

  private:
    void tick();
    Recording rec_;
    Pacing pacing_;
    double speed_;
    std::string id_;
    std::size_t next_ = 0, imuNext_ = 0;
    QTimer* timer_ = nullptr;
    QElapsedTimer clock_;
    double startOffset_ = 0;
};

/// One slice [b, e) of a recording's plate samples, with the IMU samples from imuFrom to the end of
/// the slice's time span (imuFrom is moved past them, for the next slice).
Recording sliceRecording(const Recording& r, std::size_t b, std::size_t e, std::size_t& imuFrom);
/// The first IMU sample at or after plate sample b's time (by the IMU's time stamps where it has
/// them, else by both rates from a common start).
std::size_t imuIndexAt(const Recording& r, std::size_t b);
/// Moves a recording's time axis (plate and IMU time stamps) so that t0 becomes 0.
void shiftTime(Recording& r, double t0);

}  // namespace swaylab
