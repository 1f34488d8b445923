#include "swaylab/devices/device.h"

#include <QMetaObject>
#include <chrono>

namespace swaylab {

const char* toString(DeviceState s) {
    switch (s) {
        case DeviceState::Idle:
            return "idle";
        case DeviceState::Prepared:
            return "prepared";
        case DeviceState::Running:
            return "running";
        case DeviceState::Stopped:
            return "stopped";
        case DeviceState::Finished:
            return "finished";
        case DeviceState::Error:
            return "error";
        case DeviceState::Released:
            return "released";
    }
    return "?";
}

void Device::setState(DeviceState s, const QString& msg) {
    state_.store(s);
    emit stateChanged(s, msg);
}

void Device::deliver(SampleBlock&& b) {
    b.sequence = sequence_++;
    b.host_time = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (buffer_) buffer_->push(std::move(b));
}

void Device::deliverOpenBlock(Recording& open) {
    if (open.time.empty()) return;
    SampleBlock b;
    b.device_time = open.time.front();
    b.data = std::move(open);
    open = Recording{};
    deliver(std::move(b));
}

DeviceRunner::DeviceRunner(std::unique_ptr<Device> device, std::size_t bufferBlocks, QObject* parent)
    : QObject(parent), buffer_(std::make_shared<BlockRingBuffer>(bufferBlocks)) {
    qRegisterMetaType<swaylab::DeviceState>();
    device_ = device.release();
    device_->setBuffer(buffer_);
    device_->moveToThread(&thread_);
    thread_.setObjectName("swaylab-device");
    thread_.start();
}

DeviceRunner::~DeviceRunner() {
    shutdown();
}

void DeviceRunner::prepare() {
    QMetaObject::invokeMethod(device_, &Device::prepare, Qt::QueuedConnection);
}
void DeviceRunner::start() {
    QMetaObject::invokeMethod(device_, &Device::start, Qt::QueuedConnection);
}
void DeviceRunner::stop() {
    QMetaObject::invokeMethod(device_, &Device::stop, Qt::QueuedConnection);
}
void DeviceRunner::tare() {
    QMetaObject::invokeMethod(device_, &Device::tare, Qt::QueuedConnection);
}

void DeviceRunner::shutdown() {
    if (!thread_.isRunning()) return;
    Device* d = device_;
    // Stop, release and delete the device inside its own thread, then end the thread.
    QMetaObject::invokeMethod(
        d,
        [d]() {
            d->stop();
            d->release();
            delete d;
            QThread::currentThread()->quit();
        },
        Qt::QueuedConnection);
    thread_.wait();
    device_ = nullptr;
}

}  // namespace swaylab
