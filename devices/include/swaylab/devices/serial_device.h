#pragma once
// A serial-port device speaking the SwayLab line protocol (docs/serial-protocol.md, versions 1 and
// 2) through QSerialPort, in the device's worker thread. The protocol itself is serial::Decoder; this
// class does the handshake (?, S, X), the timeouts (no header within 3 s, no sample for 1 s), the
// messages (at most one a second per kind of fault) and hands samples over in blocks, each with the
// link's counters so far. A fault never loses what was received before it.
#include <QElapsedTimer>
#include <QSerialPort>
#include <QTimer>
#include <mutex>

#include "swaylab/devices/device.h"
#include "swaylab/devices/serial_protocol.h"

namespace swaylab {

class SerialDevice : public Device {
    Q_OBJECT
  public:
    static constexpr double kHeaderTimeoutS = 3.0;  // no valid header this long after opening: stop
    static constexpr double kSilenceS = 1.0;        // no sample this long while streaming: stop

    /// `silenceS`: how long without a sample while streaming ends the recording.
    explicit SerialDevice(const QString& portPath, qint32 baud = 115200, double silenceS = kSilenceS);
    DeviceDescriptor descriptor() const override;
    /// The link's counters so far (any thread).
    serial::LinkCounters counters() const;

  public slots:
    void prepare() override;
    void start() override;
    void stop() override;
    void release() override;
    void tare() override;

  private:
    enum Kind { Garbage, Checksum, Gap, Late, Duplicate, Kinds };
    void onReadyRead();
    void onError(QSerialPort::SerialPortError e);
    void onTick();
    void handleLine(const QByteArray& line);
    void flushBlock(bool evenIfEmpty = false);
    void report(Kind k, bool now);
    void end(const QString& why);
    void send(const char* command);
    QString path_;
    qint32 baud_;
    double silenceS_;
    QSerialPort* port_ = nullptr;
    QTimer* tick_ = nullptr;
    QByteArray pending_;
    bool discarding_ = false;  // inside a line longer than the protocol allows
    bool startWanted_ = false, started_ = false, ended_ = false;
    QElapsedTimer opened_, lastSample_, lastQuery_;
    serial::Decoder decoder_;
    std::uint64_t reportedFaults_ = 0;
    // Throttled messages: what is not yet reported, per kind, and when the last message went out.
    std::uint64_t unreported_[Kinds] = {};
    QElapsedTimer lastReport_[Kinds];
    // Software tare of the plate channels (the protocol's T is reserved: the host tares).
    int tareLeft_ = 0;
    std::vector<double> tareSum_, tare_;
    std::size_t tareN_ = 0;
    mutable std::mutex m_;  // guards what other threads read: the descriptor and the counters
    DeviceDescriptor descriptor_;
    serial::LinkCounters counters_;
};

}  // namespace swaylab
