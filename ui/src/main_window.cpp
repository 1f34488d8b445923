#include "swaylab/ui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QInputDialog>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QTranslator>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>

#include <QPrintPreviewDialog>
#include <QPrinter>
#include "swaylab/core/version.h"
#include "swaylab/devices/reader.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/acquisition_session.h"
#include "swaylab/ui/device_chooser.h"
#include "swaylab/ui/import_dialog.h"
#include "swaylab/ui/live_view.h"
#include "swaylab/ui/los_view.h"
#include "swaylab/ui/patient_page.h"
#include "swaylab/ui/patients_panel.h"
#include "swaylab/ui/protocol_panel.h"
#include "swaylab/ui/report.h"
#include "swaylab/ui/review_view.h"
#include "swaylab/ui/settings_dialog.h"
#include "swaylab/ui/study_jobs.h"
#include "swaylab/ui/trends_view.h"

namespace swaylab {

bool installLanguage(const QString& language) {
    const QString lang = language.isEmpty() ? QLocale::system().name().left(2) : language;
    if (lang == QLatin1String("en")) return true;
    auto* app = new QTranslator(qApp);
    if (!app->load(QStringLiteral(":/translations/swaylab_%1.qm").arg(lang))) {
        delete app;
        return false;
    }
    QCoreApplication::installTranslator(app);
    auto* qt = new QTranslator(qApp);  // Qt's standard buttons and dialogs (qt6-translations-l10n)
    if (qt->load(QLocale(lang), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    QLocale::setDefault(QLocale(lang));
    return true;
}

namespace {
QString stateText(DeviceState s) {
    switch (s) {
        case DeviceState::Idle:
            return MainWindow::tr("idle");
        case DeviceState::Prepared:
            return MainWindow::tr("ready");
        case DeviceState::Running:
            return MainWindow::tr("running");
        case DeviceState::Stopped:
            return MainWindow::tr("stopped");
        case DeviceState::Finished:
            return MainWindow::tr("finished");
        case DeviceState::Error:
            return MainWindow::tr("error");
        case DeviceState::Released:
            return MainWindow::tr("released");
    }
    return {};
}
}  // namespace

MainWindow::MainWindow(const QString& studyDir, QWidget* parent) : QMainWindow(parent) {
    setObjectName("mainWindow");
    setWindowTitle(tr("SwayLab %1").arg(QString::fromLatin1(kVersion)));
    setWindowIcon(QIcon(QStringLiteral(":/icons/swaylab.svg")));
    session_ = new AcquisitionSession(this);

    live_ = new LiveView(this);
    live_->attach(session_);
    live_->setDisplayUnitsCm(AppSettings::load().cm);
    los_ = new LosView(this);
    los_->attach(session_);
    liveStack_ = new QStackedWidget(this);
    liveStack_->addWidget(live_);
    liveStack_->addWidget(los_);
    protocolPanel_ = new ProtocolPanel(this);
    protocolPanel_->setMaximumWidth(360);
    try {
        protocolPanel_->setProtocols(loadProtocols(), loadBatteries());
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Protocols"), QString::fromStdString(e.what()));
    }
    connect(protocolPanel_, &ProtocolPanel::startRequested, this, [this](const QString& id) {
        if (confirmEndRun(tr("End it and start"))) startProtocol(id);
    });
    auto* acquisition = new QSplitter(this);
    acquisition->setObjectName("acquisitionSplitter");
    acquisition->addWidget(protocolPanel_);
    acquisition->addWidget(liveStack_);
    acquisition->setStretchFactor(1, 1);

    page_ = new PatientPage(this);
    page_->setDisplayUnitsCm(AppSettings::load().cm);
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName("mainTabs");
    tabs_->addTab(page_, tr("&Patient"));
    tabs_->addTab(acquisition, tr("&Acquisition"));
    review_ = new ReviewView(this);
    trends_ = new TrendsView(this);
    trends_->setDisplayUnitsCm(AppSettings::load().cm);
    tabs_->addTab(review_, tr("&Review"));
    tabs_->addTab(trends_, tr("T&rends"));
    connect(page_, &PatientPage::trialActivated, this, [this](const QString& uuid) {
        review_->setDisplayUnitsCm(AppSettings::load().cm);
        if (review_->showTrial(study_.get(), uuid)) tabs_->setCurrentWidget(review_);
    });
    connect(page_, &PatientPage::trialsChanged, this, [this] {
        patients_->reload();
        trends_->show(study_.get(), patients_->selectedPatientId());
    });
    connect(review_, &ReviewView::reviewChanged, this, [this] {
        page_->refresh();
        trends_->show(study_.get(), patients_->selectedPatientId());
    });
    setCentralWidget(tabs_);

    patients_ = new PatientsPanel(this);
    auto* dock = new QDockWidget(tr("Patients"), this);
    dock->setObjectName("patientsDock");
    dock->setWidget(patients_);
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    resizeDocks({dock}, {430}, Qt::Horizontal);
    connect(patients_, &PatientsPanel::patientSelected, this, &MainWindow::onPatientSelected);
    connect(patients_, &PatientsPanel::patientsChanged, this, [this] { page_->refresh(); });
    connect(patients_, &PatientsPanel::message, this, [this](const QString& m) { showMessage(m); });
    connect(patients_, &PatientsPanel::filesDropped, this,
            [this](qint64 id, const QStringList& files) { askImport(id, files); });

    auto* tb = addToolBar(tr("Acquisition"));
    tb->setObjectName("acquisitionToolbar");
    deviceChooser_ = new DeviceChooser(this);
    tb->addWidget(new QLabel(tr(" Device: "), this));
    tb->addWidget(deviceChooser_);
    startAction_ = tb->addAction(tr("Start"));
    startAction_->setObjectName("startAction");
    startAction_->setShortcut(Qt::Key_Space);
    startAction_->setToolTip(tr("Start or stop recording (Space)"));
    connect(startAction_, &QAction::triggered, this, &MainWindow::toggleRecording);
    connect(deviceChooser_, &QComboBox::currentIndexChanged, this, [this] { session_->clearTare(); });

    deviceStatus_ = new QLabel(tr("Device: none"), this);
    deviceStatus_->setObjectName("deviceStatus");
    statusBar()->addPermanentWidget(deviceStatus_);
    registryStatus_ = new QLabel(this);
    registryStatus_->setObjectName("registryStatus");
    statusBar()->addPermanentWidget(registryStatus_);
    registryRetry_ = new QTimer(this);
    registryRetry_->setObjectName("registryRetry");
    registryRetry_->setInterval(10000);
    connect(registryRetry_, &QTimer::timeout, this, &MainWindow::retryWaitingTrials);
    connect(session_, &AcquisitionSession::deviceState, this, [this](DeviceState s, const QString& msg) {
        deviceStatus_->setText(tr("Device: %1 %2").arg(stateText(s), msg));
        if (s == DeviceState::Error) showMessage(tr("Device error: %1").arg(msg), 15000);
    });
    connect(session_, &AcquisitionSession::deviceProblem, this,
            [this](const QString& msg) { showMessage(msg); });
    buildMenus();

    if (!studyDir.isEmpty()) openStudy(studyDir);
    patients_->setStudy(study_.get());
    QSettings settings;
    restoreGeometry(settings.value("mainWindow/geometry").toByteArray());
    restoreState(settings.value("mainWindow/state").toByteArray());
    if (geometry().width() < 900) {
        resize(1280, 800);
        resizeDocks({dock}, {430}, Qt::Horizontal);
    }
}

MainWindow::~MainWindow() {
    delete run_;
    session_->stop();
}

void MainWindow::showMessage(const QString& m, int ms) {
    statusBar()->showMessage(m, ms);
}

bool MainWindow::openStudy(const QString& dir) {
    try {
        SignIn signIn;
        for (int attempt = 0;; ++attempt) {
            try {
                auto s = std::make_unique<Study>(dir, QString(), signIn);
                study_ = std::move(s);
                break;
            } catch (const ServerUnreachableError& e) {
                // A server that wants a password libpq could not find (~/.pgpass, PGPASSFILE):
                // the examiner signs in with a PostgreSQL role.
                const QString m = QString::fromStdString(e.what());
                if (attempt >= 3 || !(m.contains("password") || m.contains("authentication"))) throw;
                if (!askSignIn(dir, m, signIn)) return false;
            }
        }
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Study"),
                             tr("Cannot open the study %1: %2").arg(dir, QString::fromStdString(e.what())));
        return false;
    }
    QSettings().setValue("lastStudy", QFileInfo(dir).absoluteFilePath());
    waitingTrials_ = 0;
    registryRetry_->stop();
    showRegistryStatus();
    patients_->setStudy(study_.get());
    page_->show(study_.get(), 0);
    setWindowTitle(
        tr("SwayLab %1 — %2").arg(QString::fromLatin1(kVersion), QFileInfo(dir).absoluteFilePath()));
    if (!study_->journalProblems().isEmpty())
        QMessageBox::warning(this, tr("Interrupted recordings"),
                             tr("Some recordings interrupted last time could not be recovered now:\n%1")
                                 .arg(study_->journalProblems().join("\n")));
    if (!study_->recovered().empty())
        QMessageBox::information(
            this, tr("Recovered trials"),
            tr("%n recording(s) interrupted last time were recovered from the journal and "
               "stored with the status \"recovered\".",
               nullptr, static_cast<int>(study_->recovered().size())));
    return true;
}

bool MainWindow::askSignIn(const QString& dir, const QString& why, SignIn& signIn) {
    QDialog d(this);
    d.setObjectName("signInDialog");
    d.setWindowTitle(tr("Sign in to the registry"));
    auto* form = new QFormLayout(&d);
    std::optional<RegistryServer> server;
    try {
        server = readRegistryConf(dir);
    } catch (const std::exception&) {
    }
    // The server's refusal without the server's name (said just before it).
    QString refusal = why;
    if (server && refusal.startsWith(server->describe() + ": "))
        refusal = refusal.mid(server->describe().size() + 2);
    auto* what = new QLabel(tr("The study %1 keeps its registry on %2.\n%3")
                                .arg(dir, server ? server->describe() : tr("a server"), refusal),
                            &d);
    what->setWordWrap(true);
    form->addRow(what);
    // The role last tried: the sign-in's, else PGUSER's, else registry.conf's.
    const QString tried = !signIn.role.isEmpty()                ? signIn.role
                          : qEnvironmentVariableIsSet("PGUSER") ? qEnvironmentVariable("PGUSER")
                          : server                              ? server->user
                                                                : QString();
    auto* role = new QLineEdit(tried, &d);
    role->setObjectName("signInRole");
    auto* password = new QLineEdit(&d);
    password->setObjectName("signInPassword");
    password->setEchoMode(QLineEdit::Password);
    form->addRow(tr("&Role:"), role);
    form->addRow(tr("&Password:"), password);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &d);
    connect(buttons, &QDialogButtonBox::accepted, &d, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &d, &QDialog::reject);
    form->addRow(buttons);
    if (!signIn.role.isEmpty() || !role->text().isEmpty()) password->setFocus();
    if (d.exec() != QDialog::Accepted) return false;
    signIn.role = role->text().trimmed();
    signIn.password = password->text();
    return true;
}

void MainWindow::showRegistryStatus(const QString& problem) {
    if (!study_) {
        registryStatus_->clear();
        return;
    }
    QString text;
    if (study_->server()) {
        QString role;  // not info(): it counts every table (a million trials)
        try {
            role = study_->role();
        } catch (const std::exception&) {
        }
        text = tr("Registry: %1:%2/%3")
                   .arg(study_->server()->host)
                   .arg(study_->server()->port)
                   .arg(study_->server()->database);
        if (!role.isEmpty())
            text += tr(" · %1 (%2)").arg(role, study_->canDelete() ? tr("admin") : tr("examiner"));
    }
    if (waitingTrials_ > 0)
        text +=
            tr(" · %n trial(s) kept locally, registered when the server is back", nullptr, waitingTrials_);
    registryStatus_->setText(text.startsWith(" · ") ? text.mid(3) : text);
    registryStatus_->setToolTip(problem);
    if (!problem.isEmpty()) showMessage(tr("The registry server cannot be reached: %1").arg(problem), 20000);
}

void MainWindow::retryWaitingTrials() {
    if (!study_ || waitingTrials_ == 0) {
        registryRetry_->stop();
        return;
    }
    try {
        const int before = waitingTrials_;
        waitingTrials_ = static_cast<int>(study_->registerWaitingTrials());
        if (waitingTrials_ < before) {
            showMessage(tr("%n trial(s) recorded while the server was down are now registered.", nullptr,
                           before - waitingTrials_),
                        15000);
            page_->refresh();
            patients_->reload();
        }
    } catch (const std::exception& e) {
        registryStatus_->setToolTip(QString::fromStdString(e.what()));
    }
    if (waitingTrials_ == 0) registryRetry_->stop();
    showRegistryStatus();
}

bool MainWindow::selectPatient(const QString& mrnOrId) {
    if (!study_) return false;
    for (const auto& p : study_->listPatients())
        if (p.mrn == mrnOrId || QString::number(p.id) == mrnOrId) {
            patients_->selectPatient(p.id);
            onPatientSelected(p.id);
            return true;
        }
    return false;
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* newStudy = file->addAction(tr("&New study…"), this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Folder for the new study"));
        if (!d.isEmpty()) openStudy(d);
    });
    newStudy->setObjectName("newStudyAction");
    file->addAction(tr("&Open study…"), QKeySequence::Open, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Open a study folder"));
        if (!d.isEmpty()) openStudy(d);
    });
    file->addAction(tr("&Import recordings…"), QKeySequence(tr("Ctrl+I")), this, [this] {
        const qint64 id = patients_->selectedPatientId();
        if (!id) {
            showMessage(tr("Select a patient first."));
            return;
        }
        const QStringList f = QFileDialog::getOpenFileNames(
            this, tr("Import recordings"), QString(),
            tr("Recordings (*.c3d *.C3D *.csv *.tsv *.txt *.h5 *.zip);;All files (*)"));
        if (!f.isEmpty()) askImport(id, f);
    });
    // A phone export (phyphox, Sensor Logger) that was unzipped is a folder: one recording.
    file->addAction(tr("Import a phone &export folder…"), this, [this] {
        const qint64 id = patients_->selectedPatientId();
        if (!id) {
            showMessage(tr("Select a patient first."));
            return;
        }
        const QString d =
            QFileDialog::getExistingDirectory(this, tr("Phone export folder (phyphox, Sensor Logger)"));
        if (!d.isEmpty()) askImport(id, {d});
    });
    QAction* reanalyse = file->addAction(tr("&Re-analyse study…"), this, [this] { reanalyzeStudy(); });
    reanalyse->setObjectName("reanalyzeAction");
    reanalyse->setStatusTip(tr("Analyse every trial of the study again with the current analysis settings"));
    file->addSeparator();
    file->addAction(tr("&Settings…"), QKeySequence::Preferences, this, &MainWindow::openSettings);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = patients_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = patients_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    edit->addAction(tr("&New patient…"), QKeySequence::New, patients_, &PatientsPanel::newPatientDialog);
    edit->addAction(tr("&Edit patient…"), QKeySequence(Qt::Key_F2), patients_,
                    &PatientsPanel::editSelectedDialog);
    QAction* del =
        edit->addAction(tr("&Delete patient…"), patients_, &PatientsPanel::deleteSelectedConfirmed);
    del->setShortcut(QKeySequence::Delete);
    del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    patients_->addAction(del);
    edit->addAction(tr("&Find patient"), QKeySequence::Find, this, [this] {
        patients_->searchField()->setFocus();
        patients_->searchField()->selectAll();
    });

    QMenu* acq = menuBar()->addMenu(tr("&Acquisition"));
    acq->addAction(startAction_);
    acq->addAction(tr("&Tare"), QKeySequence(tr("Ctrl+T")), this, [this] {
        if (run_ && run_->active())
            run_->tareNow();
        else if (session_->running())
            session_->tareNext();
    });
    QAction* abort =
        acq->addAction(tr("&Abort run…"), QKeySequence(Qt::Key_Escape), this, &MainWindow::abortRunAsked);
    abort->setObjectName("abortAction");

    QMenu* report = menuBar()->addMenu(tr("Re&port"));
    report->addAction(tr("Print &preview…"), QKeySequence::Print, this, [this] {
        if (askExaminer()) printPreview();
    });
    report->addAction(tr("&Export PDF…"), QKeySequence(tr("Ctrl+E")), this, [this] {
        if (!askExaminer()) return;
        const QString f =
            QFileDialog::getSaveFileName(this, tr("Export the report"), tr("report.pdf"), tr("PDF (*.pdf)"));
        if (!f.isEmpty()) exportReport(f, QSettings().value("report/anonymised", false).toBool());
    });
    QAction* anon = report->addAction(tr("&Anonymised"));
    anon->setCheckable(true);
    anon->setChecked(QSettings().value("report/anonymised", false).toBool());
    connect(anon, &QAction::toggled, this, [](bool on) { QSettings().setValue("report/anonymised", on); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* guide =
        help->addAction(tr("&User guide"), QKeySequence::HelpContents, this, &MainWindow::showUserGuide);
    guide->setObjectName("userGuideAction");
    help->addAction(tr("&About SwayLab"), this, [this] {
        QMessageBox::about(
            this, tr("About SwayLab"),
            tr("<b>SwayLab %1</b><br>Open-source posturography workstation.<br>GPL-3.0-or-later.")
                .arg(QString::fromLatin1(softwareVersion())));
    });
}

void MainWindow::showUserGuide() {
    // docs/user-guide.md and its screenshots, compiled in (:/guide/): the same text as the
    // repository's, so that it cannot drift from what ships.
    auto* d = findChild<QDialog*>("userGuide");
    if (!d) {
        d = new QDialog(this);
        d->setObjectName("userGuide");
        d->setWindowTitle(tr("SwayLab user guide"));
        auto* browser = new QTextBrowser(d);
        browser->setObjectName("userGuideText");
        browser->setOpenExternalLinks(true);
        browser->setSource(QUrl(QStringLiteral("qrc:/guide/user-guide.md")), QTextDocument::MarkdownResource);
        auto* lay = new QVBoxLayout(d);
        lay->addWidget(browser);
        auto* close = new QDialogButtonBox(QDialogButtonBox::Close, d);
        connect(close, &QDialogButtonBox::rejected, d, &QDialog::close);
        lay->addWidget(close);
        d->resize(std::min(1000, width() - 40), std::min(900, height() - 40));
    }
    d->show();
    d->raise();
    d->activateWindow();
}

void MainWindow::onPatientSelected(qint64 id) {
    page_->show(study_.get(), id);
    try {
        trends_->show(study_.get(), id);
        if (study_ && id)
            if (const auto p = study_->patient(id)) live_->setBodyWeight(p->mass_kg * kGravity);
    } catch (const std::exception& e) {  // a registry server down: the page says so too
        showMessage(tr("The registry cannot be read now: %1").arg(QString::fromStdString(e.what())), 20000);
    }
}

int MainWindow::reanalyzeStudy(QStringList* problems) {
    if (!study_) {
        showMessage(tr("Open a study first."));
        return 0;
    }
    if (run_ && run_->active()) {
        showMessage(tr("Finish or abort the running protocol first."));
        return 0;
    }
    AnalysisOptions ao;
    try {
        ao.conventions = AppSettings::load().conventions();
    } catch (const std::exception& e) {
        showMessage(tr("Analysis settings ignored: %1").arg(QString::fromStdString(e.what())));
    }
    QStringList errs;
    bool cancelled = false;
    QElapsedTimer clock;
    clock.start();
    const int n = reanalyseStudy(study_->dir(), ao.conventions, this, errs, cancelled);
    if (problems) *problems = errs;
    page_->refresh();
    patients_->reload();
    const QString conv = QString::fromStdString(ao.conventions.preset);
    showMessage(cancelled ? tr("Re-analysis cancelled: %1 trial(s) re-analysed.").arg(n)
                          : tr("Re-analysed %1 trial(s) in %2 s (preset %3).")
                                .arg(n)
                                .arg(static_cast<double>(clock.elapsed()) / 1000.0, 0, 'f', 1)
                                .arg(conv));
    if (!errs.isEmpty()) {
        auto* box = new QMessageBox(
            QMessageBox::Warning, tr("Re-analysis"),
            tr("%n trial(s) could not be re-analysed:", nullptr, static_cast<int>(errs.size())) + "\n" +
                errs.mid(0, 10).join("\n"),
            QMessageBox::Ok, this);
        box->setObjectName("reanalyzeProblems");
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->show();
    }
    return n;
}

int MainWindow::askImport(qint64 patientId, const QStringList& files) {
    ImportDialog d(files, protocolPanel_->protocols(), this);
    if (d.exec() != QDialog::Accepted) return 0;
    return importFiles(patientId, files, d.conditions());
}

int MainWindow::importFiles(qint64 patientId, const QStringList& files, const QStringList& conditions,
                            QStringList* problems) {
    const auto pt = study_ ? study_->patient(patientId) : std::nullopt;
    if (!pt) return 0;
    ImportRequest req;
    req.patientId = patientId;
    req.files = files;
    req.conditions = conditions;
    try {
        req.conventions = AppSettings::load().conventions();
    } catch (const std::exception&) {
    }
    QStringList errs;
    const int stored = importRecordings(*study_, req, this, errs);
    page_->refresh();
    patients_->reload();
    showMessage(tr("Imported %1 of %2 recording(s) into %3.").arg(stored).arg(files.size()).arg(pt->name));
    if (problems)
        *problems = errs;
    else if (!errs.isEmpty())
        QMessageBox::warning(this, tr("Import"),
                             tr("Some files were not imported:\n%1").arg(errs.join("\n")));
    return stored;
}

namespace {
ReportOptions reportOptions(bool anonymised) {
    const AppSettings s = AppSettings::load();
    ReportOptions o;
    o.clinic = s.clinic;
    o.examiner = s.examiner;
    o.cm = s.cm;
    o.anonymised = anonymised;
    return o;
}
}  // namespace

bool MainWindow::askExaminer() {
    AppSettings s = AppSettings::load();
    if (!s.examiner.isEmpty()) return true;
    bool ok = false;
    const QString name = QInputDialog::getText(
        this, tr("Examiner"), tr("Your name as the examiner printed on reports (Settings changes it):"),
        QLineEdit::Normal, qEnvironmentVariable("USER"), &ok);
    if (!ok) return false;
    s.examiner = name.trimmed();
    s.save();
    return true;
}

int MainWindow::exportReport(const QString& path, bool anonymised, const QString& day) {
    const qint64 id = patients_->selectedPatientId();
    if (!study_ || !id) {
        showMessage(tr("Select a patient first."));
        return 0;
    }
    try {
        const ReportOptions o = reportOptions(anonymised);
        const int pages = writeReportPdf(buildReport(*study_, id, day, o), o, path);
        showMessage(tr("Report written: %1 (%2 page(s)).").arg(path).arg(pages));
        return pages;
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Report"), QString::fromStdString(e.what()));
        return 0;
    }
}

bool MainWindow::reviewTrial(const QString& uuid) {
    const auto t = study_ ? study_->trial(uuid) : std::nullopt;
    if (!t) return false;
    patients_->selectPatient(t->patient_id);
    onPatientSelected(t->patient_id);
    review_->setDisplayUnitsCm(AppSettings::load().cm);
    if (!review_->showTrial(study_.get(), uuid)) return false;
    tabs_->setCurrentWidget(review_);
    return true;
}

void MainWindow::printPreview() {
    const qint64 id = patients_->selectedPatientId();
    if (!study_ || !id) {
        showMessage(tr("Select a patient first."));
        return;
    }
    const ReportOptions o = reportOptions(QSettings().value("report/anonymised", false).toBool());
    ReportData data;
    try {
        data = buildReport(*study_, id, {}, o);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Report"), QString::fromStdString(e.what()));
        return;
    }
    QPrinter printer(QPrinter::HighResolution);
    setUpReportPage(&printer);
    printer.setResolution(kReportDpi);  // as the PDF: the same pages
    QPrintPreviewDialog preview(&printer, this);
    preview.setObjectName("reportPreview");
    connect(&preview, &QPrintPreviewDialog::paintRequested, this,
            [&](QPrinter* p) { renderReport(data, o, p); });
    preview.exec();
}

void MainWindow::openSettings() {
    AppSettings initial = AppSettings::load();
    try {
        if (study_) {
            const auto all = study_->deviceSettings();
            if (all.count("serial")) initial.serialDevice = all.at("serial");
        }
    } catch (const std::exception& e) {
        showMessage(QString::fromStdString(e.what()), 15000);
    }
    SettingsDialog d(initial, this);
    if (d.exec() != QDialog::Accepted) return;
    const AppSettings s = d.settings();
    s.save();
    if (study_) {
        try {
            study_->setDeviceSettings("serial", s.serialDevice);
        } catch (const std::exception& e) {
            QMessageBox::warning(
                this, tr("Settings"),
                tr("The study's device settings were not saved: %1").arg(QString::fromStdString(e.what())));
        }
    }
    review_->setDisplayUnitsCm(s.cm);
    trends_->setDisplayUnitsCm(s.cm);
    live_->setDisplayUnitsCm(s.cm);
    page_->setDisplayUnitsCm(s.cm);
    showMessage(tr("Settings saved."));
}

}  // namespace swaylab
