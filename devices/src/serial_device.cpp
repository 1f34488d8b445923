#include "swaylab/devices/serial_device.h"

#include <charconv>
#include <cmath>

namespace swaylab {

QByteArray serialChecksum(const QByteArray& payload) {
    unsigned char x = 0;
    for (char c : payload) x ^= static_cast<unsigned char>(c);
    return QByteArray::number(x, 16).rightJustified(2, '0').toUpper();
}

SerialLine parseSerialLine(const QByteArray& raw) {
    SerialLine l;
    QByteArray line = raw;
    while (!line.isEmpty() && (line.back() == '\r' || line.back() == '\n')) line.chop(1);
    if (line.startsWith("#SWAYLAB,")) {
        const auto parts = line.split(',');
        if (parts.size() < 4 || parts[1] != "1") {
            l.error = "header: expected #SWAYLAB,1,RATE=<Hz>,CHANNELS=...";
            return l;
        }
        for (const auto& p : parts.mid(2)) {
            if (p.startsWith("RATE=")) {
                bool ok = false;
                l.rate = p.mid(5).toDouble(&ok);
                if (!ok || !(l.rate > 0 && l.rate <= 10000)) {
                    l.error = "header: RATE must be a number of Hz in (0, 10000]";
                    return l;
                }
            } else if (p.startsWith("CHANNELS=")) {
                for (const auto& c : p.mid(9).split(';')) {
                    QByteArray name = c.trimmed();
                    const int br = name.indexOf('[');
                    if (br >= 0) name = name.left(br);
                    if (!name.isEmpty()) l.channels.push_back(name.toLower().toStdString());
                }
            }
        }
        if (l.rate <= 0 || l.channels.empty()) {
            l.error = "header: RATE and CHANNELS are required";
            return l;
        }
        l.kind = SerialLine::Header;
        return l;
    }
    const int star = line.lastIndexOf('*');
    if (star < 0 || star + 3 != line.size()) {
        l.error = "data line without *hh checksum";
        return l;
    }
    const QByteArray payload = line.left(star);
    if (serialChecksum(payload) != line.mid(star + 1).toUpper()) {
        l.kind = SerialLine::BadChecksum;
        l.error = "checksum mismatch";
        return l;
    }
    const auto fields = payload.split(',');
    if (fields.size() < 2) {
        l.error = "data line with no values";
        return l;
    }
    bool ok = false;
    l.seq = fields[0].toULongLong(&ok);
    if (!ok) {
        l.error = "sequence number is not an unsigned integer";
        return l;
    }
    for (int i = 1; i < fields.size(); ++i) {
        const double v = fields[i].toDouble(&ok);
        if (!ok) {
            l.error = "value " + std::to_string(i) + " is not a number";
            return l;
        }
        l.values.push_back(v);
    }
    l.kind = SerialLine::Data;
    return l;
}

SerialDevice::SerialDevice(const QString& portPath, qint32 baud) : path_(portPath), baud_(baud) {}

DeviceDescriptor SerialDevice::descriptor() const {
    DeviceDescriptor d;
    d.id = "serial:" + path_.toStdString();
    d.vendor = "SwayLab serial protocol v1";
    d.model = path_.toStdString();
    d.plate_rate_hz = rate_;
    for (const auto& c : channels_) d.channels.push_back({c, "", "", ""});
    return d;
}

SerialStats SerialDevice::stats() const {
    return {lines_.load(), samples_.load(), garbage_.load(), checksum_.load(), gaps_.load(), lost_.load()};
}

void SerialDevice::prepare() {
    if (!port_) {
        port_ = new QSerialPort(this);
        connect(port_, &QSerialPort::readyRead, this, &SerialDevice::onReadyRead);
        connect(port_, &QSerialPort::errorOccurred, this, &SerialDevice::onError);
        flushTimer_ = new QTimer(this);
        connect(flushTimer_, &QTimer::timeout, this, &SerialDevice::flushBlock);
    }
    port_->setPortName(path_);
    port_->setBaudRate(baud_);
    if (!port_->isOpen() && !port_->open(QIODevice::ReadWrite)) {
        setState(DeviceState::Error, QStringLiteral("%1: cannot open: %2").arg(path_, port_->errorString()));
        return;
    }
    port_->write("?\n");  // ask for the header
    setState(DeviceState::Prepared);
}

void SerialDevice::start() {
    if (!port_ || !port_->isOpen()) prepare();
    if (state() == DeviceState::Error) return;
    flushTimer_->start(20);
    setState(DeviceState::Running);
    onReadyRead();
}

void SerialDevice::stop() {
    if (flushTimer_) flushTimer_->stop();
    flushBlock();
    if (state() == DeviceState::Running) setState(DeviceState::Stopped);
}

void SerialDevice::release() {
    stop();
    if (port_ && port_->isOpen()) port_->close();
    setState(DeviceState::Released);
}

void SerialDevice::tare() {
    // Average the next second of samples and subtract it from then on.
    tareCount_ = rate_ > 0 ? static_cast<int>(rate_) : 100;
    tareAcc_.assign(channels_.size(), 0.0);
    emit problem(QStringLiteral("taring: keep the plate empty for one second"));
}

void SerialDevice::onError(QSerialPort::SerialPortError e) {
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
    if (state() == DeviceState::Error || state() == DeviceState::Released) return;
    flushBlock();  // keep everything received so far
    const QString msg = QStringLiteral("%1: %2 after %3 samples (disconnected?)")
                            .arg(path_, port_ ? port_->errorString() : QStringLiteral("error"))
                            .arg(samples_.load());
    if (flushTimer_) flushTimer_->stop();
    if (port_ && port_->isOpen()) port_->close();
    setState(DeviceState::Error, msg);
}

void SerialDevice::onReadyRead() {
    if (!port_) return;
    pending_ += port_->readAll();
    if (pending_.size() > (1 << 20)) {  // a device that never sends a newline
        garbage_.fetch_add(1);
        emit problem(QStringLiteral("%1: more than 1 MiB without a line end; discarded").arg(path_));
        pending_.clear();
    }
    int nl;
    while ((nl = pending_.indexOf('\n')) >= 0) {
        const QByteArray line = pending_.left(nl);
        pending_.remove(0, nl + 1);
        if (!line.trimmed().isEmpty()) handleLine(line);
    }
}

void SerialDevice::handleLine(const QByteArray& line) {
    lines_.fetch_add(1);
    const SerialLine l = parseSerialLine(line);
    switch (l.kind) {
        case SerialLine::Header:
            if (l.channels != channels_ || l.rate != rate_) {
                flushBlock();
                channels_ = l.channels;
                rate_ = l.rate;
                haveSeq_ = false;
            }
            return;
        case SerialLine::Garbage:
            garbage_.fetch_add(1);
            emit problem(QStringLiteral("%1: ignored a malformed line (%2)")
                             .arg(path_, QString::fromStdString(l.error)));
            return;
        case SerialLine::BadChecksum:
            checksum_.fetch_add(1);
            emit problem(QStringLiteral("%1: checksum error, sample dropped").arg(path_));
            return;
        case SerialLine::Data:
            break;
    }
    if (channels_.empty()) {
        garbage_.fetch_add(1);
        emit problem(QStringLiteral("%1: data before any header; ignored").arg(path_));
        return;
    }
    if (l.values.size() != channels_.size()) {
        garbage_.fetch_add(1);
        emit problem(QStringLiteral("%1: %2 values where the header announced %3")
                         .arg(path_)
                         .arg(l.values.size())
                         .arg(channels_.size()));
        return;
    }
    if (haveSeq_ && l.seq != lastSeq_ + 1) {
        const std::uint64_t lost = l.seq > lastSeq_ ? l.seq - lastSeq_ - 1 : 0;
        gaps_.fetch_add(1);
        lost_.fetch_add(lost);
        emit problem(
            QStringLiteral("%1: sequence gap, %2 sample(s) lost before #%3").arg(path_).arg(lost).arg(l.seq));
    }
    haveSeq_ = true;
    lastSeq_ = l.seq;
    std::vector<double> v = l.values;
    if (tareCount_ > 0) {
        for (std::size_t i = 0; i < v.size(); ++i) tareAcc_[i] += v[i];
        if (--tareCount_ == 0) {
            tare_ = tareAcc_;
            for (double& t : tare_) t /= rate_ > 0 ? rate_ : 100;
            emit problem(QStringLiteral("%1: tared").arg(path_));
        }
    }
    if (tare_.size() == v.size())
        for (std::size_t i = 0; i < v.size(); ++i)
            if (channels_[i] != "acc_v" && channels_[i].rfind("gyro", 0) != 0 &&
                channels_[i].rfind("acc", 0) != 0)
                v[i] -= tare_[i];
    // Append to the open block.
    Recording& b = block_;
    if (b.fs == 0) {
        b.fs = rate_;
        b.metadata["source"] = "serial:" + path_.toStdString();
    }
    b.time.push_back(static_cast<double>(samplesOut_) / rate_);
    auto get = [&](const char* n) -> std::optional<double> {
        for (std::size_t i = 0; i < channels_.size(); ++i)
            if (channels_[i] == n) return v[i];
        return std::nullopt;
    };
    if (get("tl")) {
        if (!b.load_cells) b.load_cells = LoadCells{};
        b.load_cells->tl.push_back(*get("tl"));
        b.load_cells->tr.push_back(get("tr").value_or(0));
        b.load_cells->bl.push_back(get("bl").value_or(0));
        b.load_cells->br.push_back(get("br").value_or(0));
    }
    if (get("fz")) {
        if (b.plates.empty()) b.plates.resize(1);
        auto& p = b.plates[0];
        p.fx.push_back(get("fx").value_or(0));
        p.fy.push_back(get("fy").value_or(0));
        p.fz.push_back(*get("fz"));
        p.mx.push_back(get("mx").value_or(0));
        p.my.push_back(get("my").value_or(0));
        p.mz.push_back(get("mz").value_or(0));
    }
    if (get("acc_ap")) {
        if (!b.imu) {
            b.imu = ImuData{};
            b.imu->fs = rate_;
        }
        b.imu->acc_ap.push_back(*get("acc_ap"));
        b.imu->acc_ml.push_back(get("acc_ml").value_or(0));
        b.imu->acc_v.push_back(get("acc_v").value_or(0));
        if (get("gyro_ap")) {
            b.imu->gyro_ap.push_back(*get("gyro_ap"));
            b.imu->gyro_ml.push_back(get("gyro_ml").value_or(0));
            b.imu->gyro_v.push_back(get("gyro_v").value_or(0));
        }
    }
    ++samplesOut_;
    samples_.fetch_add(1);
}

void SerialDevice::flushBlock() {
    deliverOpenBlock(block_);
}

}  // namespace swaylab
