// Guided protocols in the real main window, offscreen: a full Romberg run with the simulator in
// fast mode ending with two analysed trials in the study; a step-off that stops and flags the
// trial, then a redo; a serial device (pseudo-terminal) pulled mid-trial whose recorded part is
// kept; and the limits-of-stability test with its per-direction measures.
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "swaylab/core/simulation.h"
#include "swaylab/devices/replay_device.h"
#include "swaylab/devices/serial_device.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/storage/journal.h"
#include "swaylab/storage/study.h"
#include "swaylab/storage/trial_file.h"
#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/guided_session.h"
#include "swaylab/ui/los_view.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/patients_panel.h"
#include "swaylab/ui/protocol.h"
#include "swaylab/ui/protocol_panel.h"

#include "gui_fixtures.h"

using namespace swaylab;

namespace {
qint64 addPatient(MainWindow& w) {
    return test::addPatient(w, "Elena Conti", "EC-77", 165, 68, "1949-09-09");
}
using test::fastOptions;
// A simulator for 165 cm / 68 kg, empty plate for the first second.
SimulationParams simFor(const ProtocolStep& s, const Protocol& p) {
    SimulationParams sp;
    sp.height_m = 1.65;
    sp.mass_kg = 68;
    sp.condition = s.condition.simModel.toStdString();
    sp.duration_s = p.trialSeconds() + 10;
    sp.step_on_at_s = 1.0;
    sp.seed = 100 + static_cast<std::uint64_t>(s.repetition) * 7 +
              static_cast<std::uint64_t>(s.condition.id.size());
    return sp;
}
QByteArray dataLine(std::uint64_t seq, const std::vector<double>& v) {
    QByteArray p = QByteArray::number(static_cast<qulonglong>(seq));
    for (double x : v) p += "," + QByteArray::number(x, 'f', 3);
    return p + "*" + QByteArray::fromStdString(serial::checksum(p.toStdString())) + "\n";
}
}  // namespace

class TestProtocols : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_protocols");
    }
    void protocolsAreData() {
        const auto all = loadProtocols();
        QStringList ids;
        for (const auto& p : all) ids << p.id;
        for (const char* id :
             {"quiet-stance", "romberg", "mctsib", "tandem", "single-leg", "limits-of-stability"})
            QVERIFY2(ids.contains(id), id);
        const auto& mctsib = all[static_cast<std::size_t>(ids.indexOf("mctsib"))];
        QCOMPARE(mctsib.conditions.size(), std::size_t{4});
        for (const auto& c : mctsib.conditions) QVERIFY(!c.instructions.isEmpty());
        // Randomised order is reproducible from the recorded seed and keeps every condition.
        Protocol r = mctsib;
        r.randomize = true;
        r.repetitions = 2;
        const auto a = protocolSteps(r, 42), b = protocolSteps(r, 42);
        QCOMPARE(a.size(), std::size_t{8});
        for (std::size_t i = 0; i < a.size(); ++i) QCOMPARE(a[i].condition.id, b[i].condition.id);
        // A broken protocol file names the file and the field.
        QTemporaryDir dir;
        QFile f(dir.filePath("bad.json"));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(
            R"({"format":"swaylab-protocols","protocols":[{"id":"x","name":"X","duration_s":-3,"conditions":[]}]})");
        f.close();
        try {
            loadProtocols(f.fileName());
            QFAIL("no error");
        } catch (const std::exception& e) {
            const QString m = QString::fromUtf8(e.what());
            QVERIFY2(m.contains("bad.json") && m.contains("duration_s"), qPrintable(m));
        }
    }
    void fullRombergInFastMode() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 pid = addPatient(w);
        GuidedSession* g =
            w.startProtocol("romberg", fastOptions(), [](const ProtocolStep& s, const Protocol& p) {
                return std::make_unique<SimulatorDevice>(simFor(s, p), SimulatorDevice::Pacing::Fast);
            });
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 60000);
        QVERIFY(w.protocolPanel()->phaseLabel()->text().contains("Finished"));
        const auto trials = w.study()->listTrials(pid);
        QCOMPARE(trials.size(), std::size_t{2});
        QStringList conditions;
        for (const auto& t : trials) {
            conditions << t.condition;
            QCOMPARE(t.status, QString("complete"));
            QCOMPARE(t.protocol, QString("romberg"));
            QVERIFY2(std::abs(t.duration_s - 30.0) < 0.011, qPrintable(QString::number(t.duration_s)));
            // Analysed: the stored file has the measures, in the BDS normative range.
            const auto c = readTrialFile(w.study()->trialPath(t.uuid).toStdString());
            const auto area = std::find_if(c.measures.begin(), c.measures.end(), [](const StoredMeasure& m) {
                return m.id == "cop.ellipse_area_95";
            });
            QVERIFY(area != c.measures.end() && area->value);
            QVERIFY2(*area->value > 0.2e-4 && *area->value < 20e-4,
                     qPrintable(QString::number(*area->value)));
            // The trial starts on the loaded plate, tared: the mean load is the body weight.
            double fz = 0;
            for (double v : c.recording.plates[0].fz) fz += v;
            fz /= static_cast<double>(c.recording.samples());
            QVERIFY2(std::abs(fz - 68 * kGravity) < 5.0, qPrintable(QString::number(fz)));
            QVERIFY(c.recording.metadata.count("acquisition.tare_offsets"));
        }
        conditions.sort();
        QCOMPARE(conditions, QStringList({"ec-firm", "eo-firm"}));
        QCOMPARE(w.protocolPanel()->trialList()->count(), 2);
    }
    void stepOffStopsAndFlagsThenRedo() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        const qint64 pid = addPatient(w);
        int calls = 0;
        GuidedSession* g = w.startProtocol(
            "quiet-stance", fastOptions(), [&calls](const ProtocolStep& s, const Protocol& p) {
                SimulationParams sp = simFor(s, p);
                if (calls == 0) sp.step_off_at_s = 12.0;  // first trial only
                // The third (the next repetition) in real time, 4× faster: aborted while it records.
                if (calls++ == 2)
                    return std::make_unique<SimulatorDevice>(sp, SimulatorDevice::Pacing::RealTime, 0.02,
                                                             4.0);
                return std::make_unique<SimulatorDevice>(sp, SimulatorDevice::Pacing::Fast);
            });
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Flagged, 30000);
        QVERIFY2(g->message().contains("stepped off"), qPrintable(g->message()));
        QVERIFY(w.protocolPanel()->button("redoTrial")->isEnabled());
        auto trials = w.study()->listTrials(pid);
        QCOMPARE(trials.size(), std::size_t{1});
        QCOMPARE(trials[0].status, QString("flagged"));
        // Recording began after the weight check (plate loaded from 1 s, 1 s steady): ~10 s kept.
        QVERIFY2(trials[0].duration_s > 9.0 && trials[0].duration_s < 11.0,
                 qPrintable(QString::number(trials[0].duration_s)));
        const auto c = readTrialFile(w.study()->trialPath(trials[0].uuid).toStdString());
        QVERIFY(QString::fromStdString(c.recording.metadata.at("trial.flag")).contains("stepped off"));
        // Redo through the panel's button: the same condition and repetition, now complete.
        QTest::mouseClick(w.protocolPanel()->button("redoTrial"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(w.study()->listTrials(pid).size() == 2, 30000);
        trials = w.study()->listTrials(pid);
        int complete = 0;
        for (const auto& t : trials) complete += t.status == "complete" && t.repetition == 1;
        QCOMPARE(complete, 1);
        // Abort during the next repetition's recording: the run ends, and what was recorded is a
        // third trial, stored as aborted, with its samples.
        double elapsed = 0;  // [s] of the trial being recorded, as the session reports it
        connect(g, &GuidedSession::recordingProgress, g, [&elapsed](double e, double) { elapsed = e; });
        QTRY_VERIFY_WITH_TIMEOUT(g->phase() == GuidedSession::Phase::Recording && elapsed >= 2.0, 30000);
        const double atAbort = elapsed;
        g->abort();
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Aborted, 30000);
        trials = w.study()->listTrials(pid);
        QCOMPARE(trials.size(), std::size_t{3});
        const auto aborted = std::find_if(trials.begin(), trials.end(),
                                          [](const TrialRow& t) { return t.status == "aborted"; });
        QVERIFY(aborted != trials.end());
        // What was recorded up to the abort (a block of 20 ms either way, at 4x real time).
        QVERIFY2(std::abs(aborted->duration_s - atAbort) < 0.5,
                 qPrintable(QString("%1 s stored, %2 s recorded").arg(aborted->duration_s).arg(atAbort)));
        QCOMPARE(static_cast<qint64>(
                     readTrialFile(w.study()->trialPath(aborted->uuid).toStdString()).recording.samples()),
                 aborted->samples);
    }
    // In one window, as an examiner works: the tare by Ctrl+T; a patient much heavier than the
    // registry says fails the weight check (the run waits, nothing is recorded) until the examiner
    // skips it with the panel's button, which the trial records; then the left foot lifts (its load
    // cells unload onto the right ones at 20 s of the board's time) and the trial stops, flagged.
    void tareKeyWeightCheckFailureAndFootLift() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 pid = addPatient(w);  // 68 kg in the registry
        const double liftAt = 20.0;
        GuidedOptions o = fastOptions();
        o.auto_tare = false;
        o.fast = false;
        GuidedSession* g = w.startProtocol("quiet-stance", o, [&](const ProtocolStep& s, const Protocol& p) {
            SimulationParams sp = simFor(s, p);
            sp.mass_kg = 95;        // 27 kg more than registered
            sp.step_on_at_s = 3.0;  // the tare (Ctrl+T at once) well before the patient steps on
            sp.load_cells = true;
            Recording rec = simulate(sp);
            LoadCells& c = *rec.load_cells;
            for (std::size_t i = static_cast<std::size_t>(liftAt * rec.fs); i < c.size(); ++i) {
                c.tr[i] += c.tl[i] - 2.0, c.br[i] += c.bl[i] - 2.0;  // the left foot's weight goes right
                c.tl[i] = 2.0, c.bl[i] = 2.0;
            }
            return std::make_unique<ReplayDevice>(rec, ReplayDevice::Pacing::RealTime, 4.0, "replay:lift");
        });
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Tare, 10000);
        QTest::qWait(100);
        QTest::keyClick(&w, Qt::Key_T, Qt::ControlModifier);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::WeightCheck, 5000);
        // 4 s of the board's data at 95 kg: the check does not pass, and nothing is stored.
        const std::size_t at = w.session()->samples();
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->samples() > at + 400, 10000);
        QVERIFY2(g->phase() == GuidedSession::Phase::WeightCheck, qPrintable(g->message()));
        QVERIFY(w.study()->listTrials(pid).empty());
        QPushButton* skip = w.protocolPanel()->button("skipWeightCheck");
        QVERIFY(skip && skip->isEnabled());
        QTest::mouseClick(skip, Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Ready, 5000);
        QTest::mouseClick(w.protocolPanel()->button("startTrial"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Flagged, 20000);
        QVERIFY2(g->message().contains("left foot lifted"), qPrintable(g->message()));
        const auto trials = w.study()->listTrials(pid);
        QCOMPARE(trials.size(), std::size_t{1});
        QCOMPARE(trials[0].status, QString("flagged"));
        const auto c = readTrialFile(w.study()->trialPath(trials[0].uuid).toStdString());
        QCOMPARE(c.recording.metadata.at("trial.weight_check"), std::string("skipped by the examiner"));
        QVERIFY2(QString::fromStdString(c.recording.metadata.at("trial.flag")).contains("left foot lifted"),
                 c.recording.metadata.at("trial.flag").c_str());
        // The trial ends where the lift began: its last samples still carry the left foot.
        const LoadCells& lc = *c.recording.load_cells;
        const std::size_t last = lc.size() - 1;
        QVERIFY2(lc.tl[last] + lc.bl[last] > 0.2 * 95 * kGravity,
                 qPrintable(QString::number(lc.tl[last] + lc.bl[last])));
        g->abort();
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Aborted, 10000);
    }
    void serialDisconnectKeepsTheRecordedPart() {
        int master = -1, slave = -1;
        char name[256];
        QCOMPARE(::openpty(&master, &slave, name, nullptr, nullptr), 0);
        termios t;
        ::tcgetattr(slave, &t);
        ::cfmakeraw(&t);
        ::tcsetattr(slave, TCSANOW, &t);
        QTemporaryDir dir;
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 pid = addPatient(w);
        const QString port = QString::fromLatin1(name);
        GuidedSession* g = w.startProtocol(
            "quiet-stance", fastOptions(),
            // This test pulls the cable after a burst: the 1-s silence rule would end the trial first.
            [port](const ProtocolStep&, const Protocol&) {
                return std::make_unique<SerialDevice>(port, 115200, 30.0);
            });
        QVERIFY(g);
        QTRY_VERIFY(w.session()->device() && w.session()->device()->state() == DeviceState::Running);
        ::close(slave);
        // 0.5 s of empty plate (offsets of a few newtons), then 6 s of a 68-kg patient on 4 cells.
        QByteArray out = "#SWAYLAB,1,RATE=100,CHANNELS=tl[N];tr[N];bl[N];br[N]\n";
        const double q = 68 * kGravity / 4;
        for (std::uint64_t s = 0; s < 650; ++s) {
            const double on = s < 50 ? 0.0 : 1.0, sway = 3.0 * std::sin(0.02 * static_cast<double>(s));
            out += dataLine(s, {2.0 + on * (q + sway), 1.5 + on * (q + sway), 2.5 + on * (q - sway),
                                1.0 + on * (q - sway)});
        }
        for (qsizetype off = 0; off < out.size();) {
            const ssize_t n = ::write(master, out.constData() + off, static_cast<size_t>(out.size() - off));
            QVERIFY(n > 0);
            off += n;
        }
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->samples() >= 650, 10000);
        QCOMPARE(g->phase(), GuidedSession::Phase::Recording);
        // The acquisition journal holds what was recorded within a flush interval (0.25 s), written
        // by its own thread: a crash now would lose nothing of these 5 s.
        const QString journalDir = w.study()->dir() + "/journal/" + w.study()->workstation();
        auto journalSamples = [&]() -> std::size_t {
            const QStringList parts = QDir(journalDir).entryList({"*.part"}, QDir::Files);
            if (parts.size() != 1) return 0;
            return readJournal(QDir(journalDir).filePath(parts[0]).toStdString()).recording.samples();
        };
        QTRY_COMPARE_WITH_TIMEOUT(journalSamples(), std::size_t{500}, 3000);
        {
            // Opening the study meanwhile (as `swaylab-cli trials` would) leaves the live journal alone.
            Study other(w.study()->dir());
            QVERIFY(other.recovered().empty());
        }
        QCOMPARE(journalSamples(), std::size_t{500});
        ::close(master);  // pull the cable mid-trial
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Flagged, 10000);
        const auto trials = w.study()->listTrials(pid);
        QCOMPARE(trials.size(), std::size_t{1});
        QCOMPARE(trials[0].status, QString("incomplete"));
        // Recording started after 0.5 s tare + 1 s weight check: 5 s of the 6.5 s kept.
        QVERIFY2(std::abs(trials[0].duration_s - 5.0) < 0.05,
                 qPrintable(QString::number(trials[0].duration_s)));
        // The user is told, in a message and in the status bar.
        auto* box = w.findChild<QMessageBox*>("acquisitionProblem");
        QVERIFY(box);
        QVERIFY2(box->text().contains("disconnected") && box->text().contains("kept"),
                 qPrintable(box->text()));
        QVERIFY2(
            w.deviceStatus()->text().contains("error") && w.deviceStatus()->text().contains("disconnected"),
            qPrintable(w.deviceStatus()->text()));
        const auto c = readTrialFile(w.study()->trialPath(trials[0].uuid).toStdString());
        QVERIFY(c.recording.load_cells);
        QCOMPARE(c.recording.samples(), std::size_t{500});
        // Stored: the journal is gone.
        QVERIFY(QDir(journalDir).entryList({"*.part", "*.part.new"}, QDir::Files).isEmpty());
    }
    void theDeviceChooserRecordsTheEmulatorAtTwoRates() {
        // tools/serial-emulator (the protocol's second implementation) as an examiner would use it:
        // Serial device in the toolbar's chooser, its port typed in the dialog, a tandem trial. The
        // plate (load cells in kg, 80 Hz) reads 0 until the patient steps on at 1.5 s; the IMU runs
        // at 100 Hz. The stored trial holds exactly what was sent, on the device's time.
        if (QProcess::execute("python3", {"-c", "import pty"}) != 0) QSKIP("python3 is not installed");
        QTemporaryDir dir;
        const QString link = dir.path() + "/plate";
        QProcess emu;
        emu.start("python3",
                  {SWAYLAB_SOURCE_DIR "/tools/serial-emulator", "--link", link, "--truth",
                   dir.path() + "/truth.csv", "--lifetime", "90", "--plate-rate", "80", "--imu", "--imu-rate",
                   "100", "--force-unit", "kg", "--force-resolution", "0.001", "--step-on", "1.5"});
        QVERIFY(emu.waitForReadyRead(10000));
        MainWindow w(dir.path() + "/study");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 pid = test::addPatient(w, "Serial Patient", "SP-1", 175, 70);
        auto* chooser = w.findChild<QComboBox*>("deviceChooser");
        QVERIFY(chooser);
        chooser->setCurrentIndex(chooser->findData("serial"));
        QVERIFY(chooser->currentIndex() >= 0);
        // The port dialog: the examiner types the device's path and presses OK.
        QTimer typer;
        connect(&typer, &QTimer::timeout, this, [&] {
            if (auto* d = qobject_cast<QInputDialog*>(QApplication::activeModalWidget())) {
                d->setTextValue(link);
                d->accept();
            }
        });
        typer.start(50);
        GuidedSession* g = w.startProtocol("tandem", fastOptions());
        typer.stop();
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 80000);
        emu.terminate();
        emu.waitForFinished(5000);
        const auto trials = w.study()->listTrials(pid);
        QCOMPARE(trials.size(), std::size_t{1});
        QCOMPARE(trials[0].status, QString("complete"));
        const auto c = readTrialFile(w.study()->trialPath(trials[0].uuid).toStdString());
        const Recording& rec = c.recording;
        QCOMPARE(rec.fs, 80.0);
        QVERIFY(rec.imu);
        QCOMPARE(rec.imu->fs, 100.0);
        QCOMPARE(rec.samples(), std::size_t{30 * 80});
        QVERIFY2(std::abs(static_cast<double>(rec.imu->size()) - 30 * 100) <= 1,
                 qPrintable(QString::number(rec.imu->size())));
        // What was sent, by sequence number: the trial's times are from its start, on the device's
        // clock (trial.device_time_start_s); the tare of an empty plate reading 0 is 0.
        std::map<std::pair<char, long long>, std::vector<double>> sent;
        QFile f(dir.path() + "/truth.csv");
        QVERIFY(f.open(QIODevice::ReadOnly));
        for (const QByteArray& line : f.readAll().split('\n')) {
            const auto parts = line.split(',');
            if (parts.size() < 4) continue;
            std::vector<double> v;
            for (qsizetype i = 3; i < parts.size(); ++i) v.push_back(parts[i].toDouble());
            sent[{parts[0].at(0), parts[1].toLongLong()}] = v;
        }
        const double t0 = std::stod(rec.metadata.at("trial.device_time_start_s"));
        for (std::size_t i = 0; i < rec.samples(); ++i) {
            const auto& v = sent.at({'P', std::llround((rec.time[i] + t0) * 80)});
            QCOMPARE(rec.load_cells->tl[i], v[0] * 9.80665);
            QCOMPARE(rec.load_cells->br[i], v[3] * 9.80665);
        }
        for (std::size_t i = 0; i < rec.imu->size(); ++i) {
            const auto& v = sent.at({'I', std::llround((rec.imu->time[i] + t0) * 100)});
            QCOMPARE(rec.imu->acc_ap[i], v[0]);
            QCOMPARE(rec.imu->gyro_ap[i], v[3]);
        }
        QCOMPARE(rec.load_cells->length_ap, 0.4);  // declared in the device's header
        QCOMPARE(rec.metadata.at("load_cells.geometry"), std::string("from the device's header"));
    }
    void anImuAloneIsRefusedWithAReason() {
        // A serial device with an IMU and no plate: the guided protocol says it needs a plate (it
        // waited for a load for ever).
        if (QProcess::execute("python3", {"-c", "import pty"}) != 0) QSKIP("python3 is not installed");
        QTemporaryDir dir;
        const QString link = dir.path() + "/imu";
        QProcess emu;
        emu.start("python3", {SWAYLAB_SOURCE_DIR "/tools/serial-emulator", "--link", link, "--lifetime", "30",
                              "--plate", "none", "--imu", "--imu-rate", "50"});
        QVERIFY(emu.waitForReadyRead(10000));
        MainWindow w(dir.path() + "/study");
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        test::addPatient(w, "Imu Only", "IO-1", 170, 70);
        GuidedSession* g = w.startProtocol(
            "quiet-stance", fastOptions(),
            [link](const ProtocolStep&, const Protocol&) { return std::make_unique<SerialDevice>(link); });
        QVERIFY(g);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Flagged, 10000);
        QVERIFY2(g->message().contains("no force-plate data"), qPrintable(g->message()));
        g->abort();
        emu.terminate();
        emu.waitForFinished(5000);
    }
    void limitsOfStabilityGivesPerDirectionMeasures() {
        QTemporaryDir dir;
        MainWindow w(dir.path());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const qint64 pid = addPatient(w);
        GuidedOptions o = fastOptions();
        o.fast = false;  // real-time pacing (6× faster): the simulated subject reacts to the cues
        GuidedSession* g =
            w.startProtocol("limits-of-stability", o, [](const ProtocolStep& s, const Protocol& p) {
                SimulationParams sp = simFor(s, p);
                sp.duration_s = p.trialSeconds() + 20;
                sp.imu = false;
                return std::make_unique<SimulatorDevice>(sp, SimulatorDevice::Pacing::RealTime, 0.02, 6.0);
            });
        QVERIFY(g);
        QVERIFY(w.losView()->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(w.losView()->activeTarget() >= 0, 20000);
        QTRY_COMPARE_WITH_TIMEOUT(g->phase(), GuidedSession::Phase::Finished, 60000);
        const auto& r = g->losResults();
        QCOMPARE(r.size(), std::size_t{8});
        for (const auto& d : r) {
            const QString id = QString::fromStdString(d.target.id);
            QVERIFY2(d.reason.english().empty(),
                     qPrintable(id + ": " + QString::fromStdString(d.reason.english())));
            QVERIFY(d.reaction_time_s && d.movement_velocity_deg_s && d.endpoint_excursion_pct &&
                    d.maximum_excursion_pct && d.directional_control_pct);
            // The simulated subject leans to 85 % of each target 0.45 s after seeing it; the cue is
            // timed when it is shown, so only the device's lead over the screen (a fraction of a
            // drain) and the onset detection come on top: 0.52-0.56 s seen. No detector may report
            // less than the simulated 0.45 s.
            qInfo("%s: rt %.2f s, mxe %.0f %%, dcl %.0f %%", qPrintable(id), *d.reaction_time_s,
                  *d.maximum_excursion_pct, *d.directional_control_pct);
            QVERIFY2(*d.reaction_time_s >= 0.45 && *d.reaction_time_s < 1.2,
                     qPrintable(id + QString(" rt %1").arg(*d.reaction_time_s)));
            QVERIFY2(std::abs(*d.maximum_excursion_pct - 85) < 12,
                     qPrintable(id + QString(" mxe %1").arg(*d.maximum_excursion_pct)));
            QVERIFY2(*d.directional_control_pct > 60,
                     qPrintable(id + QString(" dcl %1").arg(*d.directional_control_pct)));
        }
        // The screen's table: 8 directions and the composite; and the stored trial has them too.
        QCOMPARE(w.losView()->results()->rowCount(), 9);
        const auto trials = w.study()->listTrials(pid);
        QCOMPARE(trials.size(), std::size_t{1});
        const auto c = readTrialFile(w.study()->trialPath(trials[0].uuid).toStdString());
        int los = 0;
        for (const auto& m : c.measures)
            if (m.id.rfind("los.", 0) == 0 && m.value) ++los;
        QCOMPARE(los, 40);
    }
};

QTEST_MAIN(TestProtocols)
#include "tst_protocols.moc"
