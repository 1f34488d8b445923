#pragma once
// Trial review: stabilogram with the 95 % ellipse (convention selectable), COP and COM time series
// (every COM method selectable), power spectrum and stabilogram-diffusion plot, IMU sway angle,
// quality flags shaded on the plots; first the clinical view (the measures with norms, at sensible
// precision, with the norm's median and P5–P95, the band and a note in words; the visit's
// quotients), behind a switch the whole research set (id, name, value, unit, norm, z) with the
// convention footnote; a limits-of-stability trial shows its per-direction results and plot
// instead. Notes and accept/reject with a reason; plots export as PNG, SVG or PDF and the table
// copies as tab-separated text.
#include <QWidget>
#include <optional>

#include "swaylab/core/analysis.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/norms.h"

class QCustomPlot;
class QComboBox;
class QLabel;
class QTableWidget;
class QCheckBox;
class QStackedWidget;
class QTabWidget;
class QPlainTextEdit;
class QLineEdit;
class QPushButton;

namespace swaylab {

class ReviewView : public QWidget {
    Q_OBJECT
  public:
    explicit ReviewView(QWidget* parent = nullptr);
    /// Shows a stored trial; false (and a message) when its file cannot be read.
    bool showTrial(Study* study, const QString& uuid);
    QString uuid() const { return uuid_; }
    void setDisplayUnitsCm(bool cm);

    QCustomPlot* plot(const QString& name) const;  // stabilogram, timeseries, spectrum, diffusion, imu
    QComboBox* ellipseChooser() const { return ellipse_; }
    QComboBox* comChooser() const { return com_; }
    QComboBox* normsChooser() const { return norms_; }
    QTableWidget* table() const { return table_; }             // the research set
    QTableWidget* clinicalTable() const { return clinical_; }  // the clinical view (or LOS)
    QCheckBox* researchSwitch() const { return research_; }
    QLabel* sessionQuotients() const { return session_; }
    QLabel* normStatus() const { return normStatus_; }
    QLabel* header() const { return header_; }
    /// Area of the ellipse drawn [m²] (for tests: it follows the chosen convention).
    double shownEllipseArea() const { return shownArea_; }
    /// Writes one plot; the format follows the suffix (.png, .svg, .pdf). Returns false on failure.
    bool exportPlot(const QString& name, const QString& path);
    /// The measure table as tab-separated text (also put on the clipboard by copyTable()).
    QString tableText() const;
    void copyTable();
    /// Stores the review (accepted/rejected, reason, notes) in the study.
    bool setReview(const QString& status, const QString& reason);

  signals:
    void reviewChanged(QString uuid);

  private:
    static constexpr int kNoteColumn = 7;  // the research table's last column (why a measure is null)
    void redraw();
    void drawImu();
    void fillTable();
    void fillClinical();  // review_tables.cpp
    void showLos();       // review_tables.cpp: the per-direction table and plot of an LOS trial
    bool los_ = false;
    int autoNameWidth_ = -1;  // the name column's width as fitNameColumn set it [px]
    /// The measure-name column at most half of the table's width (see the constructor); on a resize
    /// (`onResize`), not after the user has set its width.
    void fitNameColumn(bool onResize);
    bool eventFilter(QObject* watched, QEvent* event) override;
    Study* study_ = nullptr;
    QString uuid_;
    TrialFileContents file_;
    TrialResult result_;
    Conventions conventions_;
    std::vector<NormTable> tables_;
    double age_ = -1, shownArea_ = 0;
    bool cm_ = true;
    QLabel *header_, *footnote_, *normStatus_, *flags_;
    QComboBox *ellipse_, *com_, *norms_;
    QCustomPlot *stab_, *series_, *spectrum_, *diffusion_, *imu_;
    QTableWidget *table_, *clinical_;
    QCheckBox* research_;
    QStackedWidget* measureStack_;
    QLabel *session_, *losPlot_;
    QTabWidget* plots_;
    bool trunkShownForImuAlone_ = false;  // the trunk tab was chosen for an IMU recorded alone
    QPlainTextEdit* notes_;
    QLineEdit* reason_;
};

}  // namespace swaylab
