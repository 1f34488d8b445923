#pragma once
// The clinical report of one visit: clinic header, patient, test date and examiner; per condition
// the stabilogram with its 95 % ellipse, the COP/COM time series and the measure table against the
// norms; Romberg quotients and sensory ratios; quality flags; a footer with the method, the
// conventions, the software version and the page numbers. Rendered as real text (QTextDocument)
// onto any paged device: QPdfWriter for `swaylab-cli report`, QPrinter for print and preview.
#include <QImage>
#include <QPagedPaintDevice>
#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

#include "swaylab/core/analysis.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/norms.h"

namespace swaylab {

struct ReportOptions {
    QString clinic = QStringLiteral("SwayLab posturography");  // header, may hold several lines
    QString examiner;                                          // empty: from the trials
    bool anonymised = false;  // no name, MRN or birth date: a pseudonym and the age only
    QString normsId = QStringLiteral("bds2016");
    bool cm = true;          // display units: cm (as the norms) or mm
    QString interpretation;  // the clinician's interpretation; empty: lines to write it by hand
};

struct ReportMeasure {
    std::string id;
    QString name, unit;
    std::optional<double> value;  // display units; median over the condition's trials
    double valueSi = 0;
    std::string unitSi;
    Text reason;  // why the value is missing
    std::optional<NormComparison> norm;
};

struct ReportCondition {
    QString condition, label;
    std::vector<QString> uuids;  // complete trials used (the median is over these)
    std::vector<ReportMeasure> measures;
    TrialResult plotted;  // the first trial, re-analysed with its recorded conventions, for the plots
    std::vector<std::pair<std::string, std::string>> conventions;
    QStringList quality;
};

/// One direction of a limits-of-stability trial, as stored (display units: s, °/s, %).
struct ReportLosDirection {
    std::string id;  // forward, forward_right, ...
    QString label;
    std::optional<double> reaction_s, velocity_deg_s, endpoint_pct, maximum_pct, control_pct;
    Text reason;  // why values are missing
};

struct ReportLos {
    QString uuid;
    int repetition = 1;
    std::vector<ReportLosDirection> directions;  // the eight, clockwise from forward
    /// The means over the directions that have a value (NeuroCom's composite).
    std::optional<double> reaction_s, velocity_deg_s, endpoint_pct, maximum_pct, control_pct;
    TrialResult plotted;  // re-analysed for the COM path
};

struct ReportData {
    Patient patient;
    QString displayName, examiner, protocols;
    QString visitIso;   // the visit's day, YYYY-MM-DD
    QString visitDate;  // as printed: the day, or (anonymised) "day N since the first visit"
    int daysSinceFirstVisit = 0;
    int age = -1;
    std::vector<ReportCondition> conditions;  // quiet-stance conditions (not LOS, not unlabelled)
    std::vector<ReportLos> los;               // the visit's limits-of-stability trials
    QStringList unconditioned;                // trials without a condition: listed, not compared
    QStringList ratios;                       // Romberg quotients, sensory ratios, equilibrium scores
    QStringList quality;                      // every flag of every trial
    QString conventionsText, normsCitation, normsName, version;
};

/// The conventions recorded with a trial's results; the defaults when they cannot be read.
Conventions recordedConventions(const std::vector<std::pair<std::string, std::string>>& described);

/// A limits-of-stability trial's stored per-direction results and composite, and its COM path
/// (re-analysed with the recorded conventions) for the plot.
ReportLos reportLos(const QString& uuid, int repetition, const TrialFileContents& contents);
/// Collects the visit (`day` YYYY-MM-DD; empty: the latest) of a patient. Trials rejected in review
/// are left out; flagged or incomplete ones are listed in the quality section but not in medians.
/// Throws std::runtime_error when the patient or the visit has no trials.
ReportData buildReport(const Study& study, qint64 patientId, const QString& day, const ReportOptions& opt);

/// The report's page: A4, its margins, 300 dpi where the device has a resolution to set. The print
/// preview and the PDF use the same, so that they lay out the same pages.
void setUpReportPage(QPagedPaintDevice* device);
inline constexpr int kReportDpi = 300;
/// Draws the report on `device` (A4 expected). Returns the number of pages.
int renderReport(const ReportData& data, const ReportOptions& opt, QPagedPaintDevice* device);
/// Writes a PDF atomically (temporary file, then rename). Throws std::runtime_error with the path.
int writeReportPdf(const ReportData& data, const ReportOptions& opt, const QString& path);

/// Plots as images (also used by the review screen's exports): stabilogram with the ellipse
/// (mean removed, ml horizontal, 1:1), and ap/ml time series of COP and COM.
QImage stabilogramImage(const TrialResult& r, const Conventions& c, QSize size, bool cm);
QImage timeSeriesImage(const TrialResult& r, QSize size, bool cm);
/// The visit at a glance: for each condition, each measure with norms placed on the norm's
/// percentile scale (bands within / borderline / above norms), as NeuroCom's composite page.
QImage summaryChartImage(const ReportData& d, QSize size);
/// A limits-of-stability trial: the eight targets and the COM's path [°].
QImage losImage(const ReportLos& los, QSize size);

}  // namespace swaylab
