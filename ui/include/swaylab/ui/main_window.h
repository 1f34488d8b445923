#pragma once
// The workstation's main window: patients (dock), the patient page, guided acquisition with the
// live view or the limits-of-stability screen, menus with the usual shortcuts, drag-and-drop import.
#include <QComboBox>
#include <QMainWindow>
#include <QPointer>
#include <QToolBar>
#include <memory>

#include "swaylab/core/simulation.h"
#include "swaylab/ui/guided_session.h"

class QTabWidget;
class QStackedWidget;
class QLabel;
class QTimer;

namespace swaylab {

class AcquisitionSession;
class DeviceChooser;
class LiveView;
class LosView;
class PatientPage;
class PatientsPanel;
class ProtocolPanel;
class ReviewView;
class TrendsView;
class Study;

/// Installs the translations of `language` ("en", "it"; empty: the system's) for SwayLab and, when
/// installed, Qt's own dialogs, and sets the default locale. Returns false when there is none.
bool installLanguage(const QString& language);

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    /// `studyDir` may be empty (no study open yet).
    explicit MainWindow(const QString& studyDir = {}, QWidget* parent = nullptr);
    ~MainWindow() override;
    bool openStudy(const QString& dir);
    /// Selects the patient with this MRN (or numeric id); false when there is none.
    bool selectPatient(const QString& mrnOrId);
    Study* study() const { return study_.get(); }
    LiveView* liveView() const { return live_; }
    LosView* losView() const { return los_; }
    AcquisitionSession* session() const { return session_; }
    PatientsPanel* patients() const { return patients_; }
    PatientPage* patientPage() const { return page_; }
    ProtocolPanel* protocolPanel() const { return protocolPanel_; }
    QTabWidget* tabs() const { return tabs_; }
    ReviewView* review() const { return review_; }
    TrendsView* trends() const { return trends_; }
    /// The report of the selected patient's latest visit (or `day`) as PDF; returns the pages.
    int exportReport(const QString& path, bool anonymised, const QString& day = {});
    void printPreview();
    /// Asks for the examiner's name when the settings have none (the first report); false when the
    /// user cancels.
    bool askExaminer();
    /// Opens a stored trial on the review screen (selects its patient).
    bool reviewTrial(const QString& uuid);
    void openSettings();
    /// Help ▸ User guide (F1): docs/user-guide.md with its pictures, compiled in.
    void showUserGuide();
    GuidedSession* run() const { return run_; }
    DeviceChooser* deviceChooser() const { return deviceChooser_; }
    QLabel* deviceStatus() const { return deviceStatus_; }
    /// Trials recorded while the registry's server was unreachable and not registered yet.
    int waitingTrials() const { return waitingTrials_; }
    /// A message in the status bar for `ms` milliseconds.
    void showMessage(const QString& m, int ms = 8000);
    /// Starts the simulator (real-time pacing) as a free-running live device (no protocol).
    void startSimulator(const SimulationParams& p = {});
    /// Starts the device chosen in the toolbar (asks for the port or file where needed).
    void startSelectedDevice();
    void stopAcquisition();
    /// Runs protocols for the selected patient, one after another in this window: `spec` is a
    /// protocol id, a battery id (protocols.json) or a comma list of them. Without a factory, the
    /// devices come from the toolbar's choice (asked once for the whole battery). A run still
    /// recording is ended first, its trial stored as aborted. Returns the first protocol's run, or
    /// nullptr (and says why) when no patient is selected or an id is unknown.
    GuidedSession* startProtocol(const QString& spec, GuidedOptions opt = {},
                                 GuidedSession::DeviceFactory factory = {});
    /// Asks before a running protocol is ended ("End protocol" / "Continue recording"); true when
    /// the examiner ends it, or when no run is active. `action` names the ending button.
    bool confirmEndRun(const QString& action);
    /// The simulated subject runs this many times faster than real time (demonstrations).
    void setDemoSpeed(double s) { demoSpeed_ = s; }
    /// Imports recordings into a patient, one condition per file ("" for none; a missing entry: the
    /// file's own): read and analysed in a worker thread, stored here, with a progress dialog that
    /// can cancel. Returns the number stored; problems are listed per file.
    int importFiles(qint64 patientId, const QStringList& files, const QStringList& conditions = {},
                    QStringList* problems = nullptr);
    /// The import dialog (the files by name, a condition for each), then importFiles().
    int askImport(qint64 patientId, const QStringList& files);
    /// Re-analyses every trial of the study with the analysis settings (File → Re-analyse study):
    /// in a worker thread (its own registry connection), with a progress dialog that can cancel.
    /// Returns the number re-analysed; problems, if any, are listed per trial.
    int reanalyzeStudy(QStringList* problems = nullptr);

  signals:
    /// The last protocol of a battery (or the only one) ended: the trials stored by the whole
    /// battery, and whether every protocol ran to its end.
    void batteryFinished(int trialsStored, bool complete);

  protected:
    void closeEvent(QCloseEvent* e) override;

  private:
    void buildMenus();
    void onPatientSelected(qint64 id);
    void toggleRecording();
    void updateStartAction();
    void abortRunAsked();
    GuidedSession* runNextProtocol();
    struct BatteryRun {
        QStringList ids;  // the protocols, in order
        int next = 0;     // the next one to run
        GuidedOptions opt;
        GuidedSession::DeviceFactory factory;
        int stored = 0;
        QString name;  // a battery's name; empty for a single protocol or a list
        bool dockWasVisible = false;
    };
    BatteryRun battery_;
    quint64 runGeneration_ = 0;
    double demoSpeed_ = 1.0;
    GuidedSession::DeviceFactory deviceFactory(const Patient& p, bool* ok);
    AcquisitionSession* session_;
    LiveView* live_;
    LosView* los_;
    PatientsPanel* patients_;
    PatientPage* page_;
    ReviewView* review_;
    TrendsView* trends_;
    ProtocolPanel* protocolPanel_;
    QTabWidget* tabs_;
    QStackedWidget* liveStack_;
    QAction* startAction_;
    DeviceChooser* deviceChooser_;
    QLabel* deviceStatus_;
    std::unique_ptr<Study> study_;
    /// Where the registry is (a server: which one, and the role signed in as), and the trials kept
    /// locally while its server is unreachable; retried every 10 s until they are registered.
    QLabel* registryStatus_;
    QTimer* registryRetry_;
    int waitingTrials_ = 0;
    void showRegistryStatus(const QString& problem = {});
    /// Asks for the PostgreSQL role and password of the registry of `dir` (`why`: the server's
    /// refusal); false when cancelled.
    bool askSignIn(const QString& dir, const QString& why, SignIn& signIn);
    void retryWaitingTrials();
    QPointer<GuidedSession> run_;
};

}  // namespace swaylab
