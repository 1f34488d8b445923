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
    GuidedSession* run() const { return run_; }
    DeviceChooser* deviceChooser() const { return deviceChooser_; }
    QLabel* deviceStatus() const { return deviceStatus_; }
    /// Starts the simulator (real-time pacing) as a free-running live device (no protocol).
    void startSimulator(const SimulationParams& p = {});
    /// Starts the device chosen in the toolbar (asks for the port or file where needed).
    void startSelectedDevice();
    void stopAcquisition();
    /// Runs a protocol for the selected patient. Without a factory, devices come from the
    /// toolbar's choice. Returns nullptr (and says why) when no patient is selected.
    GuidedSession* startProtocol(const QString& protocolId, GuidedOptions opt = {},
                                 GuidedSession::DeviceFactory factory = {});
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

  protected:
    void closeEvent(QCloseEvent* e) override;

  private:
    void buildMenus();
    void onPatientSelected(qint64 id);
    void toggleRecording();
    GuidedSession::DeviceFactory deviceFactory(const Patient& p, bool* ok);
    void showMessage(const QString& m, int ms = 8000);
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
    QPointer<GuidedSession> run_;
};

}  // namespace swaylab
