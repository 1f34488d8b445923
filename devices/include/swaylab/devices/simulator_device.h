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
    SimulatorDevice(const SimulationParams& p, Pacing pacing, double blockSeconds = 0.02);
    DeviceDescriptor descriptor() const override;

  public slots:
    void prepare() override;
    void start() override;
    void stop() override;
    void release() override;
    void tare() override;

  private:
    void tick();
    SimulationParams params_;
    Pacing pacing_;
    double blockSeconds_;
    std::unique_ptr<BodySimulator> sim_;
    QTimer* timer_ = nullptr;
    QElapsedTimer clock_;
    double fzOffset_ = 0.0;  // tare offset [N]
};

}  // namespace swaylab
