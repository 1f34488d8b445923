#pragma once
// A serial-port device speaking the SwayLab line protocol (docs/serial-protocol.md) through
// QSerialPort, in the device's worker thread. Garbage lines, checksum errors, sequence gaps and a
// disconnect are each reported (problem() / Error state); samples received before them are kept.
#include <QByteArray>
#include <QElapsedTimer>
#include <QSerialPort>
#include <QTimer>
#include <atomic>

#include "swaylab/devices/device.h"

namespace swaylab {

/// Parses one line of the protocol. Public for tests and fuzzing.
struct SerialLine {
    enum Kind { Header, Data, Garbage, BadChecksum } kind = Garbage;
    double rate = 0;
    std::vector<std::string> channels;  // header
    std::uint64_t seq = 0;              // data
    std::vector<double> values;
    std::string error;  // why it is garbage
};
SerialLine parseSerialLine(const QByteArray& line);
/// The protocol checksum (XOR of the bytes) as two upper-case hex digits.
QByteArray serialChecksum(const QByteArray& payload);

struct SerialStats {
    std::uint64_t lines = 0, samples = 0, garbage = 0, checksumErrors = 0, gaps = 0, lostSamples = 0;
};

class SerialDevice : public Device {
    Q_OBJECT
  public:
    explicit SerialDevice(const QString& portPath, qint32 baud = 115200);
    DeviceDescriptor descriptor() const override;
    /// Counters (updated in the device thread; read after stop or through the signal).
    SerialStats stats() const;

  public slots:
    void prepare() override;
    void start() override;
    void stop() override;
    void release() override;
    void tare() override;

  private:
    void onReadyRead();
    void onError(QSerialPort::SerialPortError e);
    void flushBlock();
    void handleLine(const QByteArray& line);
    QString path_;
    qint32 baud_;
    QSerialPort* port_ = nullptr;
    QTimer* flushTimer_ = nullptr;
    QByteArray pending_;
    double rate_ = 0;
    std::vector<std::string> channels_;
    Recording block_;
    bool haveSeq_ = false;
    std::uint64_t lastSeq_ = 0, samplesOut_ = 0;
    std::vector<double> tare_;
    int tareCount_ = 0;
    std::vector<double> tareAcc_;
    std::atomic<std::uint64_t> lines_{0}, samples_{0}, garbage_{0}, checksum_{0}, gaps_{0}, lost_{0};
};

}  // namespace swaylab
