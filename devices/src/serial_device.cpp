#include "swaylab/devices/serial_device.h"

#include <cmath>

namespace swaylab {

namespace {
std::vector<Series*> plateChannels(Recording& b) {
    std::vector<Series*> ch;
    if (b.load_cells) ch = {&b.load_cells->tl, &b.load_cells->tr, &b.load_cells->bl, &b.load_cells->br};
    if (!b.plates.empty())
        for (Series* s : {&b.plates[0].fx, &b.plates[0].fy, &b.plates[0].fz, &b.plates[0].mx, &b.plates[0].my,
                          &b.plates[0].mz})
            ch.push_back(s);
    return ch;
}
}  // namespace

SerialDevice::SerialDevice(const QString& portPath, qint32 baud, double silenceS)
    : path_(portPath), baud_(baud), silenceS_(silenceS) {
    descriptor_.id = "serial:" + path_.toStdString();
    descriptor_.vendor = "SwayLab serial protocol";
    descriptor_.model = path_.toStdString();
}

DeviceDescriptor SerialDevice::descriptor() const {
    std::lock_guard<std::mutex> g(m_);
    return descriptor_;
}

serial::LinkCounters SerialDevice::counters() const {
    std::lock_guard<std::mutex> g(m_);
    return counters_;
}

void SerialDevice::send(const char* command) {
    if (port_ && port_->isOpen()) port_->write(command);
}

void SerialDevice::prepare() {
    if (!port_) {
        port_ = new QSerialPort(this);
        connect(port_, &QSerialPort::readyRead, this, &SerialDevice::onReadyRead);
        connect(port_, &QSerialPort::errorOccurred, this, &SerialDevice::onError);
        tick_ = new QTimer(this);
        connect(tick_, &QTimer::timeout, this, &SerialDevice::onTick);
    }
    port_->setPortName(path_);
    port_->setBaudRate(baud_);
    if (!port_->isOpen() && !port_->open(QIODevice::ReadWrite)) {
        setState(DeviceState::Error, QStringLiteral("%1: cannot open: %2").arg(path_, port_->errorString()));
        return;
    }
    opened_.start();
    lastQuery_.start();
    send("?\n");  // identify: the device answers with its header
    tick_->start(20);
    setState(DeviceState::Prepared);
}

void SerialDevice::start() {
    if (!port_ || !port_->isOpen()) prepare();
    if (state() == DeviceState::Error) return;
    startWanted_ = true;
    if (decoder_.header() && !started_) {
        started_ = true;
        if (decoder_.header()->version == 2) send("S\n");
    }
    lastSample_.start();
    setState(DeviceState::Running);
    onReadyRead();
}

void SerialDevice::stop() {
    if (started_ && decoder_.header() && decoder_.header()->version == 2) send("X\n");
    if (port_ && port_->isOpen()) port_->flush();
    for (int k = 0; k < Kinds; ++k) report(static_cast<Kind>(k), true);  // what is not yet said
    flushBlock(true);
    if (tick_) tick_->stop();
    if (state() == DeviceState::Running) setState(DeviceState::Stopped);
}

void SerialDevice::release() {
    stop();
    if (port_ && port_->isOpen()) port_->close();
    setState(DeviceState::Released);
}

void SerialDevice::tare() {
    // Average the plate's next second and subtract it from then on.
    const auto& h = decoder_.header();
    tareLeft_ = h && h->plate.rate_hz > 0 ? static_cast<int>(std::lround(h->plate.rate_hz)) : 100;
    tareSum_.clear();
    tareN_ = 0;
    emit problem(QStringLiteral("taring: keep the plate empty for one second"));
}

void SerialDevice::end(const QString& why) {
    if (ended_) return;
    ended_ = true;
    if (started_ && decoder_.header() && decoder_.header()->version == 2) send("X\n");
    for (int k = 0; k < Kinds; ++k) report(static_cast<Kind>(k), true);
    flushBlock(true);  // keep everything received so far
    if (tick_) tick_->stop();
    setState(DeviceState::Error, why);
}

void SerialDevice::onError(QSerialPort::SerialPortError e) {
    if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError) return;
    if (ended_ || state() == DeviceState::Error || state() == DeviceState::Released) return;
    const QString msg = QStringLiteral("%1: %2 after %3 samples (disconnected?)")
                            .arg(path_, port_ ? port_->errorString() : QStringLiteral("error"))
                            .arg(decoder_.counters().samples());
    end(msg);
    if (port_ && port_->isOpen()) port_->close();
}

void SerialDevice::onReadyRead() {
    if (!port_ || ended_) return;
    pending_ += port_->readAll();
    int nl;
    while (!ended_ && (nl = static_cast<int>(pending_.indexOf('\n'))) >= 0) {
        const QByteArray line = pending_.left(nl);
        pending_.remove(0, nl + 1);
        if (discarding_) {  // the end of an over-long line
            discarding_ = false;
            continue;
        }
        if (!line.trimmed().isEmpty()) handleLine(line);
    }
    if (!ended_ && pending_.size() >= static_cast<qsizetype>(serial::kMaxLineBytes)) {
        // A line longer than the protocol allows (or a device that never sends '\n'): one garbage
        // line, discarded up to its end.
        if (!discarding_) {
            handleLine(pending_.left(static_cast<qsizetype>(serial::kMaxLineBytes)));
            discarding_ = true;
        }
        pending_.clear();
    }
}

void SerialDevice::handleLine(const QByteArray& line) {
    // Before start, only headers: a version-1 device streams at once, and its trial starts at start().
    const bool running = state() == DeviceState::Running;
    if (!running && !line.startsWith("#SWAYLAB,")) return;
    const bool hadHeader = decoder_.header().has_value();
    const serial::Decoder::Event ev =
        decoder_.feed(std::string_view(line.constData(), static_cast<size_t>(line.size())));
    using E = serial::Decoder::Event;
    switch (ev) {
        case E::Fatal:
            end(QStringLiteral("%1: %2").arg(path_, QString::fromStdString(decoder_.fatal())));
            return;
        case E::Header:
            if (!hadHeader) {
                const serial::Header& h = *decoder_.header();
                std::lock_guard<std::mutex> g(m_);
                descriptor_.vendor = "SwayLab serial protocol " + std::to_string(h.version);
                if (!h.device.empty()) descriptor_.model = h.device + " on " + path_.toStdString();
                descriptor_.plate_rate_hz = h.hasPlate() ? h.plate.rate_hz : 0;
                descriptor_.imu_rate_hz = h.hasImu() ? (h.one_stream ? h.plate.rate_hz : h.imu.rate_hz) : 0;
                for (const serial::Stream* s : {&h.plate, &h.imu})
                    for (const serial::Channel& c : s->channels)
                        descriptor_.channels.push_back(
                            {c.name, "", "",
                             c.name.rfind("acc", 0) == 0 || c.name.rfind("gyro", 0) == 0 ? "imu"
                             : h.hasLoadCells()                                          ? "load_cells"
                                                                                         : "plate"});
            }
            if (startWanted_ && !started_) {
                started_ = true;
                lastSample_.start();
                if (decoder_.header()->version == 2) send("S\n");
            }
            return;
        case E::Sample:
            lastSample_.start();
            break;
        case E::Gap:
            lastSample_.start();
            report(Gap, false);
            break;
        case E::Garbage:
            report(Garbage, false);
            break;
        case E::Checksum:
            report(Checksum, false);
            break;
        case E::Late:
            report(Late, false);
            break;
        case E::Duplicate:
            report(Duplicate, false);
            break;
        case E::BeforeHeader:
            break;
    }
}

void SerialDevice::report(Kind k, bool now) {
    if (!now) ++unreported_[k];
    if (unreported_[k] == 0) return;
    // The first of a kind at once, then at most one message a second with the count.
    if (!now && lastReport_[k].isValid() && lastReport_[k].elapsed() < 1000) return;
    const serial::LinkCounters& c = decoder_.counters();
    const QString detail = QString::fromStdString(decoder_.detail());
    const std::uint64_t n = unreported_[k];
    QString msg;
    switch (k) {
        case Garbage:
            msg = QStringLiteral("%1: %2 line(s) that are not protocol lines dropped (%3 in all; last: %4)")
                      .arg(path_)
                      .arg(n)
                      .arg(c.garbage)
                      .arg(detail);
            break;
        case Checksum:
            msg = QStringLiteral("%1: %2 line(s) with a wrong checksum dropped (%3 in all)")
                      .arg(path_)
                      .arg(n)
                      .arg(c.checksum);
            break;
        case Gap:
            msg = QStringLiteral("%1: %2 sequence gap(s), %3 sample(s) lost in all (last: %4)")
                      .arg(path_)
                      .arg(n)
                      .arg(c.lost)
                      .arg(detail);
            break;
        case Late:
            msg = QStringLiteral("%1: %2 late sample(s) dropped (last: %3)").arg(path_).arg(n).arg(detail);
            break;
        case Duplicate:
            msg =
                QStringLiteral("%1: %2 repeated sample(s) dropped (last: %3)").arg(path_).arg(n).arg(detail);
            break;
        case Kinds:
            return;
    }
    unreported_[k] = 0;
    lastReport_[k].start();
    emit problem(msg);
}

void SerialDevice::onTick() {
    if (ended_) return;
    for (int k = 0; k < Kinds; ++k)
        if (unreported_[k] && lastReport_[k].isValid() && lastReport_[k].elapsed() >= 1000)
            report(static_cast<Kind>(k), true);
    if (!decoder_.header()) {
        if (opened_.elapsed() >= static_cast<qint64>(kHeaderTimeoutS * 1000)) {
            const auto before = decoder_.counters().before_header;
            end(QStringLiteral(
                    "%1: no SwayLab header within %2 s of opening (%3 line(s) received, %4 of them "
                    "data lines; is the baud rate %5 right, and does the device answer '?'?)")
                    .arg(path_)
                    .arg(kHeaderTimeoutS)
                    .arg(decoder_.counters().lines)
                    .arg(before)
                    .arg(baud_));
            return;
        }
        if (lastQuery_.elapsed() >= 1000) {
            send("?\n");
            lastQuery_.start();
        }
        return;
    }
    if (state() == DeviceState::Running && started_ &&
        lastSample_.elapsed() >= static_cast<qint64>(silenceS_ * 1000)) {
        const auto t = decoder_.lastTime();
        end(QStringLiteral("%1: the device went silent: no sample for %2 s (after %3 sample(s)%4)")
                .arg(path_)
                .arg(silenceS_)
                .arg(decoder_.counters().samples())
                .arg(t ? QStringLiteral(", the last at %1 s").arg(*t, 0, 'f', 3) : QString()));
        return;
    }
    if (state() == DeviceState::Running) flushBlock(decoder_.counters().faults() != reportedFaults_);
}

void SerialDevice::flushBlock(bool evenIfEmpty) {
    {
        std::lock_guard<std::mutex> g(m_);
        counters_ = decoder_.counters();
    }
    Recording b = decoder_.takeBlock();
    if (b.time.empty() && !(b.imu && b.imu->size() > 0) && !evenIfEmpty) return;
    reportedFaults_ = decoder_.counters().faults();
    if (!b.time.empty()) {
        // Software tare of the plate's channels (load cells or six axes).
        const std::vector<Series*> ch = plateChannels(b);
        const std::size_t n = b.time.size();
        std::size_t i = 0;
        if (tareLeft_ > 0) {
            tareSum_.resize(ch.size(), 0.0);
            for (; i < n && tareLeft_ > 0; ++i, --tareLeft_, ++tareN_)
                for (std::size_t c = 0; c < ch.size(); ++c) tareSum_[c] += (*ch[c])[i];
            if (tareLeft_ == 0) {
                tare_ = tareSum_;
                for (double& v : tare_) v /= static_cast<double>(tareN_);
                emit problem(QStringLiteral("%1: tared").arg(path_));
            }
        }
        if (tare_.size() == ch.size())
            for (std::size_t c = 0; c < ch.size(); ++c)
                for (double& v : *ch[c]) v -= tare_[c];
    }
    SampleBlock sb;
    sb.device_time = !b.time.empty()                 ? b.time.front()
                     : b.imu && !b.imu->time.empty() ? b.imu->time.front()
                                                     : 0.0;
    sb.data = std::move(b);
    deliver(std::move(sb));
}

}  // namespace swaylab
