#include "swaylab/ui/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "swaylab/core/version.h"
#include "swaylab/devices/reader.h"
#include "swaylab/devices/replay_device.h"
#include "swaylab/devices/serial_device.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/devices/wbb_device.h"

#include <QFileDialog>
#include <QInputDialog>
#include "swaylab/storage/study.h"
#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/live_view.h"

namespace swaylab {

MainWindow::MainWindow(const QString& studyDir, QWidget* parent) : QMainWindow(parent) {
    setObjectName("mainWindow");
    setWindowTitle(tr("SwayLab %1").arg(QString::fromLatin1(kVersion)));
    session_ = new AcquisitionSession(this);
    live_ = new LiveView(this);
    live_->attach(session_);
    setCentralWidget(live_);

    patients_ = new QListWidget(this);
    patients_->setObjectName("patientList");
    patients_->setAccessibleName(tr("Patients"));
    auto* dock = new QDockWidget(tr("Patients"), this);
    dock->setObjectName("patientsDock");
    dock->setWidget(patients_);
    addDockWidget(Qt::LeftDockWidgetArea, dock);

    auto* tb = addToolBar(tr("Acquisition"));
    tb->setObjectName("acquisitionToolbar");
    deviceChooser_ = new QComboBox(this);
    deviceChooser_->setObjectName("deviceChooser");
    deviceChooser_->setAccessibleName(tr("Device"));
    deviceChooser_->addItem(tr("Simulator"), QStringLiteral("sim"));
    deviceChooser_->addItem(tr("Serial device…"), QStringLiteral("serial"));
    deviceChooser_->addItem(tr("Wii Balance Board…"), QStringLiteral("wbb"));
    deviceChooser_->addItem(tr("Replay a file…"), QStringLiteral("replay"));
    tb->addWidget(deviceChooser_);
    startAction_ = tb->addAction(tr("Start"));
    startAction_->setShortcut(Qt::Key_Space);
    startAction_->setToolTip(tr("Start or stop recording (Space)"));
    connect(startAction_, &QAction::triggered, this, [this] {
        if (session_->running())
            stopAcquisition();
        else
            startSimulator();
    });
    connect(session_, &AcquisitionSession::deviceState, this, [this](DeviceState s, const QString& msg) {
        statusBar()->showMessage(tr("Device: %1 %2").arg(QString::fromLatin1(toString(s)), msg));
    });
    connect(session_, &AcquisitionSession::deviceProblem, this,
            [this](const QString& msg) { statusBar()->showMessage(msg, 8000); });
    statusBar()->showMessage(tr("Device: none"));

    if (!studyDir.isEmpty()) {
        try {
            study_ = std::make_unique<Study>(studyDir);
        } catch (const std::exception& e) {
            QMessageBox::warning(
                this, tr("Study"),
                tr("Cannot open the study %1: %2").arg(studyDir, QString::fromStdString(e.what())));
        }
    }
    reloadPatients();
    QSettings settings;
    restoreGeometry(settings.value("mainWindow/geometry").toByteArray());
    restoreState(settings.value("mainWindow/state").toByteArray());
    if (geometry().width() < 900) resize(1200, 720);
}

MainWindow::~MainWindow() {
    session_->stop();
}

void MainWindow::reloadPatients() {
    patients_->clear();
    if (!study_) {
        patients_->addItem(tr("(no study open)"));
        return;
    }
    for (const auto& p : study_->listPatients()) {
        auto* it = new QListWidgetItem(tr("%1  —  %2 cm, %3 kg").arg(p.name).arg(p.height_cm).arg(p.mass_kg));
        it->setData(Qt::UserRole, p.id);
        patients_->addItem(it);
    }
    if (patients_->count() == 0) patients_->addItem(tr("(no patients yet)"));
}

void MainWindow::startSimulator(const SimulationParams& p) {
    session_->start(std::make_unique<SimulatorDevice>(p, SimulatorDevice::Pacing::RealTime));
    startAction_->setText(tr("Stop"));
}

void MainWindow::startSelectedDevice() {
    const QString kind = deviceChooser_->currentData().toString();
    std::unique_ptr<Device> dev;
    if (kind == "sim") {
        startSimulator();
        return;
    }
    if (kind == "serial") {
        bool ok = false;
        const QString port =
            QInputDialog::getText(this, tr("Serial device"), tr("Port (SwayLab line protocol):"),
                                  QLineEdit::Normal, QStringLiteral("/dev/ttyUSB0"), &ok);
        if (!ok || port.isEmpty()) return;
        dev = std::make_unique<SerialDevice>(port);
    } else if (kind == "wbb") {
        QStringList found;
        for (const auto& b : discoverBalanceBoards()) found << QString::fromStdString(b.path);
        bool ok = false;
        const QString path =
            found.isEmpty()
                ? QInputDialog::getText(this, tr("Wii Balance Board"),
                                        tr("No board found (pair it and load hid-wiimote). Event device:"),
                                        QLineEdit::Normal, QStringLiteral("/dev/input/event0"), &ok)
                : QInputDialog::getItem(this, tr("Wii Balance Board"), tr("Board:"), found, 0, false, &ok);
        if (!ok || path.isEmpty()) return;
        dev = std::make_unique<WbbDevice>(path);
    } else {
        const QString file = QFileDialog::getOpenFileName(
            this, tr("Replay a recording"), QString(),
            tr("Recordings (*.h5 *.c3d *.C3D *.csv *.tsv *.txt);;All files (*)"));
        if (file.isEmpty()) return;
        try {
            dev = std::make_unique<ReplayDevice>(readRecording(file.toStdString()),
                                                 ReplayDevice::Pacing::RealTime, 1.0,
                                                 "replay:" + file.toStdString());
        } catch (const std::exception& e) {
            QMessageBox::warning(this, tr("Replay"), QString::fromStdString(e.what()));
            return;
        }
    }
    session_->start(std::move(dev));
    startAction_->setText(tr("Stop"));
}

void MainWindow::stopAcquisition() {
    session_->stop();
    startAction_->setText(tr("Start"));
}

void MainWindow::closeEvent(QCloseEvent* e) {
    session_->stop();
    QSettings settings;
    settings.setValue("mainWindow/geometry", saveGeometry());
    settings.setValue("mainWindow/state", saveState());
    e->accept();
}

}  // namespace swaylab
