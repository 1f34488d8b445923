#pragma once
// The device interface (BrainFlow-style lifecycle prepare → start → stop → release) and the runner
// that owns the worker thread. A device lives in its worker thread; it reports errors through the
// status signal, never by an exception across threads, and hands data over only through the
// bounded ring buffer.
#include <QObject>
#include <QString>
#include <QThread>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "swaylab/devices/ring_buffer.h"

namespace swaylab {

struct ChannelInfo {
    std::string name;   // e.g. fx, cop_ap, acc_ap
    std::string unit;   // SI unit
    std::string axis;   // ap, ml, v or empty
    std::string group;  // plate, load_cells, imu
};

struct DeviceDescriptor {
    std::string id;      // sim, serial:/dev/ttyUSB0, wbb:/dev/input/event5, replay:file
    std::string vendor;  // human-readable identity
    std::string model;
    double plate_rate_hz = 0;  // 0 if no plate
    double imu_rate_hz = 0;    // 0 if no IMU
    std::vector<ChannelInfo> channels;
};

enum class DeviceState { Idle, Prepared, Running, Stopped, Finished, Error, Released };
const char* toString(DeviceState);

class Device : public QObject {
    Q_OBJECT
  public:
    explicit Device(QObject* parent = nullptr) : QObject(parent) {}
    ~Device() override = default;
    virtual DeviceDescriptor descriptor() const = 0;
    DeviceState state() const { return state_.load(); }
    /// Where blocks go. Set before start(); shared with the consumer.
    void setBuffer(std::shared_ptr<BlockRingBuffer> b) { buffer_ = std::move(b); }

  public slots:
    /// Each slot runs in the device's thread (invoke them queued, or through DeviceRunner).
    virtual void prepare() = 0;
    virtual void start() = 0;
    virtual void stop() = 0;
    virtual void release() = 0;
    /// Zero the load channels with the plate empty (averages the next samples).
    virtual void tare() = 0;

  signals:
    void stateChanged(swaylab::DeviceState state, QString message);
    /// A problem the user must know about (checksum errors, sequence gap, disconnect).
    void problem(QString message);

  protected:
    void setState(DeviceState s, const QString& msg = {});
    void deliver(SampleBlock&& b);
    /// Hands over the samples accumulated in `open` as one block (device time = its first time stamp)
    /// and leaves `open` empty; does nothing when it holds no samples.
    void deliverOpenBlock(Recording& open);
    std::shared_ptr<BlockRingBuffer> buffer_;
    std::uint64_t sequence_ = 0;

  private:
    std::atomic<DeviceState> state_{DeviceState::Idle};
};

/// Owns a device and its worker thread; all calls are non-blocking and safe from the GUI thread.
class DeviceRunner : public QObject {
    Q_OBJECT
  public:
    DeviceRunner(std::unique_ptr<Device> device, std::size_t bufferBlocks, QObject* parent = nullptr);
    ~DeviceRunner() override;  // stops, releases and joins the thread
    Device* device() const { return device_; }
    std::shared_ptr<BlockRingBuffer> buffer() const { return buffer_; }
    void prepare();
    void start();
    void stop();
    void tare();
    /// Stops the device and ends the thread (waits for it; called from the destructor).
    void shutdown();

  private:
    QThread thread_;
    Device* device_ = nullptr;  // owned: deleted in its thread at shutdown
    std::shared_ptr<BlockRingBuffer> buffer_;
};

}  // namespace swaylab

Q_DECLARE_METATYPE(swaylab::DeviceState)
