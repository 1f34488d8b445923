#include "swaylab/ui/main_window.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "swaylab/core/version.h"
#include "swaylab/devices/simulator_device.h"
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
    startAction_ = tb->addAction(tr("Start simulator"));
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

void MainWindow::stopAcquisition() {
    session_->stop();
    startAction_->setText(tr("Start simulator"));
}

void MainWindow::closeEvent(QCloseEvent* e) {
    session_->stop();
    QSettings settings;
    settings.setValue("mainWindow/geometry", saveGeometry());
    settings.setValue("mainWindow/state", saveState());
    e->accept();
}

}  // namespace swaylab
