#pragma once
#include <QComboBox>
#include <QListWidget>
#include <QMainWindow>
#include <QToolBar>
#include <memory>

#include "swaylab/core/simulation.h"

namespace swaylab {

class AcquisitionSession;
class LiveView;
class Study;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    /// `studyDir` may be empty (no study open yet).
    explicit MainWindow(const QString& studyDir = {}, QWidget* parent = nullptr);
    ~MainWindow() override;
    LiveView* liveView() const { return live_; }
    AcquisitionSession* session() const { return session_; }
    QListWidget* patientList() const { return patients_; }
    /// Starts the simulator (real-time pacing) as the live device.
    void startSimulator(const SimulationParams& p = {});
    /// Starts the device chosen in the toolbar (asks for the port or file where needed).
    void startSelectedDevice();
    QComboBox* deviceChooser() const { return deviceChooser_; }
    void stopAcquisition();

  protected:
    void closeEvent(QCloseEvent* e) override;

  private:
    void reloadPatients();
    AcquisitionSession* session_;
    LiveView* live_;
    QListWidget* patients_;
    QAction* startAction_;
    QComboBox* deviceChooser_;
    std::unique_ptr<Study> study_;
};

}  // namespace swaylab
