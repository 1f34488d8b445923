#pragma once
// The physiological simulator behind the device interface: real-time pacing with absolute deadlines
// (samples due = elapsed × rate, so timer jitter never accumulates), or as fast as possible.
#include <QElapsedTimer>
#include <QTimer>
#include <memory>

#include "swaylab/core/simulation.h"
#include "swaylab/devices/device.h"

namespace swaylab {

class SimulatorDevice : public Device {
    Q_OBJECT
  public:
    enum class Pacing { RealTime, Fast };
    /// `speed` > 1 runs real-time pacing that many times faster than the wall clock (tests, demos).
    SimulatorDevice(const SimulationParams& p, Pacing pacing, double blockSeconds = 0.02, double speed = 1.0);
    DeviceDescriptor descriptor() const override;

  public slots:
    void prepare() override;
    void start() override;
    void stop() override;
    void release() override;
    void tare() override;
    /// The simulated subject reacts to a cue: leans to (ap, ml) [rad] after `reaction_s` of device
    /// time, over `move_s`. Queued from the GUI thread like every slot.
    void lean(double ap_rad, double ml_rad, double reaction_s, double move_s);

  private:
    void tick();
    SimulationParams params_;
    Pacing pacing_;
    double blockSeconds_;
    double speed_ = 1.0;
    std::unique_ptr<BodySimulator> sim_;
    QTimer* timer_ = nullptr;
    QElapsedTimer clock_;
    double fzOffset_ = 0.0;  // tare offset [N]
};

}  // namespace swaylab
