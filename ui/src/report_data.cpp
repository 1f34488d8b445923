// The report's content: the visit's trials collected, medians per condition, norms, quotients,
// the limits of stability and the quality notes.
#include "swaylab/ui/report.h"

#include <QAbstractTextDocumentLayout>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDate>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QTextBlock>
#include <QTextCursor>
#include <QTextDocument>
#include <QUrl>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "swaylab/core/version.h"
#include "swaylab/storage/exports.h"
#include "swaylab/storage/trial_file.h"
#include "swaylab/ui/clinical_measures.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/protocol.h"

namespace swaylab {

namespace {

// The measures of the report, in order. The first three have published norms (BDS/PDS).
const std::vector<std::string> kReportMeasures = {
    "cop.ellipse_area_95",  "cop.mean_velocity",    "cop.mean_power_frequency",
    "cop.mean_velocity.ap", "cop.mean_velocity.ml", "cop.rms.ap",
    "cop.rms.ml",           "cop.range.ap",         "cop.range.ml",
    "cop.path_length",      "cop.f95.ap",           "cop.f95.ml",
    "com.equilibrium_score"};

}  // namespace

Conventions recordedConventions(const std::vector<std::pair<std::string, std::string>>& d) {
    try {
        return Conventions::fromDescription(d);
    } catch (const std::exception&) {
        return Conventions{};
    }
}

ReportLos reportLos(const QString& uuid, int repetition, const TrialFileContents& c) {
    ReportLos l;
    l.uuid = uuid;
    l.repetition = repetition;
    auto value = [&](const std::string& id) -> std::pair<std::optional<double>, Text> {
        for (const auto& m : c.measures)
            if (m.id == id) return {m.value, m.reason};
        return {std::nullopt, Text(std::string())};
    };
    constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
    for (const LosTarget& target : losTargets(LosLimits{}, 100.0)) {
        ReportLosDirection dir;
        dir.id = target.id;
        dir.label = losDirectionLabel(target.id);
        const std::string base = "los." + target.id + ".";
        auto take = [&](const char* name, std::optional<double>& out, double scale) {
            const auto [v, why] = value(base + name);
            if (v)
                out = *v * scale;
            else if (dir.reason.empty())
                dir.reason = why;
        };
        take("reaction_time", dir.reaction_s, 1.0);
        take("movement_velocity", dir.velocity_deg_s, kDegPerRad);
        take("endpoint_excursion", dir.endpoint_pct, 1.0);
        take("maximum_excursion", dir.maximum_pct, 1.0);
        take("directional_control", dir.control_pct, 1.0);
        l.directions.push_back(dir);
    }
    auto mean = [&](std::optional<double> ReportLosDirection::*field) -> std::optional<double> {
        double s = 0;
        int n = 0;
        for (const auto& d : l.directions)
            if (d.*field) s += *(d.*field), ++n;
        return n ? std::optional<double>(s / n) : std::nullopt;
    };
    l.reaction_s = mean(&ReportLosDirection::reaction_s);
    l.velocity_deg_s = mean(&ReportLosDirection::velocity_deg_s);
    l.endpoint_pct = mean(&ReportLosDirection::endpoint_pct);
    l.maximum_pct = mean(&ReportLosDirection::maximum_pct);
    l.control_pct = mean(&ReportLosDirection::control_pct);
    AnalysisOptions ao;
    ao.conventions = recordedConventions(c.conventions);
    ao.all_com_methods = false;
    l.plotted = analyze(c.recording, ao);
    return l;
}

ReportData buildReport(const Study& study, qint64 patientId, const QString& dayIn, const ReportOptions& opt) {
    const auto pt = study.patient(patientId);
    if (!pt) throw std::runtime_error("report: no patient with id " + std::to_string(patientId));
    const auto all = study.listTrials(patientId);
    if (all.empty()) throw std::runtime_error("report: patient " + pt->name.toStdString() + " has no trials");
    QString day = dayIn;
    if (day.isEmpty()) day = latestDay(all);
    ReportData d;
    d.patient = *pt;
    d.visitIso = day;
    d.visitDate = day;
    d.version = QString::fromLatin1(softwareVersion());
    d.age = ageYears(pt->birth_date, QDate::fromString(day, Qt::ISODate));
    {
        QString first = day;
        for (const auto& t : all) first = std::min(first, t.recorded_utc.left(10));
        d.daysSinceFirstVisit = static_cast<int>(
            QDate::fromString(first, Qt::ISODate).daysTo(QDate::fromString(day, Qt::ISODate)));
    }
    if (opt.anonymised) {
        // The research export's pseudonym (one per patient, salted per study), and the visit as days
        // since the first: no name, MRN, birth date or calendar date.
        d.displayName = QObject::tr("Patient %1").arg(patientPseudonym(study, patientId));
        d.visitDate = QObject::tr("day %1 since the first visit").arg(d.daysSinceFirstVisit);
    } else {
        d.displayName = pt->name;
    }
    std::vector<NormTable> tables;
    try {
        tables = builtinNormTables();
    } catch (const std::exception&) {
    }
    const NormTable* norms = nullptr;
    for (const auto& t : tables)
        if (t.id == opt.normsId) norms = &t;
    if (norms) d.normsCitation = norms->citation, d.normsName = norms->name;
    QStringList examiners, protocols;
    std::map<QString, std::size_t> index;
    std::vector<std::map<std::string, std::vector<double>>> values;  // per condition: measure → trials
    for (const auto& t : all) {
        if (t.recorded_utc.left(10) != day) continue;
        const QString protocolName = protocolLabel(t.protocol);
        if (!protocols.contains(protocolName)) protocols << protocolName;
        if (t.review_status == QLatin1String("rejected")) {
            d.quality << QObject::tr("%1, trial %2: rejected in review (%3); not used.")
                             .arg(conditionLabel(t.condition))
                             .arg(t.repetition)
                             .arg(t.review_reason);
            continue;
        }
        TrialFileContents c;
        try {
            c = readTrialFile(study.trialPath(t.uuid).toStdString(), true, TrialSource::OwnStudy);
        } catch (const std::exception& e) {
            d.quality << QObject::tr("%1: the trial file cannot be read (%2); not used.")
                             .arg(t.uuid, QString::fromStdString(e.what()));
            continue;
        }
        if (!c.info.examiner.empty() && !examiners.contains(QString::fromStdString(c.info.examiner)))
            examiners << QString::fromStdString(c.info.examiner);
        for (const QualityFlag& f : c.quality) {
            if (f.severity == Severity::Info) continue;
            const QString message = qualityText(f.text);
            const QString where = flagWhere(f.id, f.spans);
            d.quality << (where.isEmpty() ? QObject::tr("%1, trial %2: %3")
                                                .arg(conditionLabel(t.condition))
                                                .arg(t.repetition)
                                                .arg(message)
                                          : QObject::tr("%1, trial %2: %3 (%4)")
                                                .arg(conditionLabel(t.condition),
                                                     QString::number(t.repetition), message, where));
        }
        if (t.status != QLatin1String("complete")) {
            d.quality << QObject::tr("%1, trial %2: %3 (%4 s recorded); not used in the medians.")
                             .arg(conditionLabel(t.condition))
                             .arg(t.repetition)
                             .arg(termLabel(t.status))
                             .arg(t.duration_s, 0, 'f', 1);
            continue;
        }
        // A limits-of-stability trial: its per-direction results, not quiet-stance measures.
        if (isLosTrial(t.protocol, t.condition)) {
            d.los.push_back(reportLos(t.uuid, t.repetition, c));
            continue;
        }
        // A trial without a condition has no norms, no quotients: listed only.
        if (t.condition.isEmpty()) {
            const QString file = t.device.startsWith("import:") ? t.device.mid(7) : QString();
            d.unconditioned
                << QObject::tr("%1 %2 (%3): no condition, not compared with the norms")
                       .arg(
                           QDateTime::fromString(t.recorded_utc, Qt::ISODate).toLocalTime().toString("HH:mm"),
                           file.isEmpty() ? protocolName : file, protocolName);
            continue;
        }
        if (!index.count(t.condition)) {
            index[t.condition] = d.conditions.size();
            ReportCondition rc;
            rc.condition = t.condition;
            rc.label = conditionLabel(t.condition);
            rc.conventions = c.conventions;
            AnalysisOptions ao;
            ao.conventions = recordedConventions(c.conventions);
            ao.all_com_methods = false;
            rc.plotted = analyze(c.recording, ao);
            d.conditions.push_back(std::move(rc));
            values.emplace_back();
        }
        ReportCondition& rc = d.conditions[index[t.condition]];
        rc.uuids.push_back(t.uuid);
        for (const auto& sm : c.measures)
            if (sm.value) values[index[t.condition]][sm.id].push_back(*sm.value);
        // The measures present in the condition's trials, in report order.
        const bool plate =
            std::any_of(kReportMeasures.begin(), kReportMeasures.end(), [&](const std::string& id) {
                return std::any_of(c.measures.begin(), c.measures.end(),
                                   [&](const StoredMeasure& m) { return m.id == id && m.value; });
            });
        for (const auto& id : plate || c.recording.samples() > 0 ? kReportMeasures : trunkMeasureIds()) {
            auto it = std::find_if(rc.measures.begin(), rc.measures.end(),
                                   [&](const ReportMeasure& m) { return m.id == id; });
            const auto sm = std::find_if(c.measures.begin(), c.measures.end(),
                                         [&](const StoredMeasure& m) { return m.id == id; });
            if (sm == c.measures.end()) continue;
            if (it == rc.measures.end()) {
                ReportMeasure m;
                m.id = id;
                m.unitSi = sm->unit;
                m.name = measureName(id);
                rc.measures.push_back(m);
                it = rc.measures.end() - 1;
            }
            if (!sm->value && it->reason.english().empty()) it->reason = sm->reason;  // values: medians below
        }
    }
    if (d.conditions.empty() && d.quality.isEmpty() && d.unconditioned.isEmpty() && d.los.empty())
        throw std::runtime_error("report: no trials of " + pt->name.toStdString() + " on " +
                                 day.toStdString());
    // Medians over the trials of each condition.
    for (std::size_t ci = 0; ci < d.conditions.size(); ++ci) {
        ReportCondition& rc = d.conditions[ci];
        for (auto& m : rc.measures) {
            const auto& v = values[ci][m.id];
            if (v.empty()) continue;
            m.valueSi = median(v);
            const DisplayValue dv = displayValue(m.valueSi, m.unitSi, opt.cm);
            m.value = dv.value;
            m.unit = dv.unit;
            if (norms && d.age >= 0 && norms->hasNorms(QString::fromStdString(m.id)))
                m.norm = compareWithNorms(*norms, QString::fromStdString(m.id), m.valueSi, d.age,
                                          rc.condition, rc.conventions);
        }
        for (auto& m : rc.measures)
            if (!m.value) {
                const DisplayValue dv = displayValue(1.0, m.unitSi, opt.cm);
                m.unit = dv.unit;
            }
    }
    // Session summary: Romberg quotients, sensory ratios and equilibrium scores of the medians (the
    // registry's key measures of the same trials: the patient page and the review show the same).
    d.ratios = sessionSummary(all, day).lines();
    d.examiner = !opt.examiner.isEmpty() ? opt.examiner : examiners.join(", ");
    d.protocols = protocols.join(", ");
    if (!d.conditions.empty()) {
        QStringList cs;
        for (const auto& [k, v] : d.conditions.front().conventions)
            cs << QStringLiteral("%1 = %2").arg(QString::fromStdString(k), QString::fromStdString(v));
        d.conventionsText = cs.join("; ");
    }
    return d;
}

}  // namespace swaylab
