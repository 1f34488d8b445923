#include "swaylab/ui/clinical_measures.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "swaylab/ui/measure_text.h"

namespace swaylab {

double median(std::vector<double> v) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

QString significant(double v, int digits) {
    if (!std::isfinite(v)) return QStringLiteral("—");
    if (v == 0) return QLocale().toString(0.0, 'f', 0);
    // Fixed notation with as many decimals as the digits need ("2.17", "217", "0.0851"): never the
    // exponent form a clinician would misread.
    const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(v))));
    const int decimals = std::max(0, digits - 1 - magnitude);
    const double scale = std::pow(10.0, magnitude - digits + 1);
    const double rounded = decimals > 0 ? v : std::round(v / scale) * scale;
    return QLocale().toString(rounded, 'f', decimals);
}

const std::vector<std::string>& trunkMeasureIds() {
    static const std::vector<std::string> ids = {"imu.sway_angle_rms.ap",   "imu.sway_angle_rms.ml",
                                                 "imu.sway_angle_range.ap", "imu.sway_angle_range.ml",
                                                 "imu.acc_rms.ap",          "imu.acc_rms.ml",
                                                 "imu.ellipse_area_95"};
    return ids;
}

std::vector<ClinicalRow> clinicalRows(const std::vector<StoredMeasure>& measures, const NormTable& table,
                                      double age, const QString& condition,
                                      const std::vector<std::pair<std::string, std::string>>& conventions,
                                      bool cm) {
    std::vector<ClinicalRow> rows;
    for (const StoredMeasure& m : measures) {
        const QString id = QString::fromStdString(m.id);
        const bool score = m.id == "com.equilibrium_score";
        if (!table.hasNorms(id) && !score) continue;
        ClinicalRow r;
        r.id = m.id;
        r.name = measureName(m.id);
        if (!m.value) {
            r.value = QCoreApplication::translate("Review", "not computed");
            r.unit = displayValue(1.0, m.unit, cm).unit;
            r.note = qualityText(m.reason);
            rows.push_back(r);
            continue;
        }
        const DisplayValue dv = displayValue(*m.value, m.unit, cm);
        r.value = significant(dv.value);
        r.unit = dv.unit;
        if (score) {
            r.note = QCoreApplication::translate(
                "ClinicalMeasures",
                "100: no sway; 0: sway reaching the limits of stability (NeuroCom's definition).");
            rows.push_back(r);
            continue;
        }
        if (age < 0 || condition.isEmpty()) {
            r.band = QCoreApplication::translate("ClinicalMeasures", "not compared");
            r.note = condition.isEmpty()
                         ? QCoreApplication::translate(
                               "ClinicalMeasures", "The trial has no condition: set it on the patient page.")
                         : QCoreApplication::translate("ClinicalMeasures",
                                                       "No birth date: the age group is unknown.");
            rows.push_back(r);
            continue;
        }
        const NormComparison c = compareWithNorms(table, id, *m.value, age, condition, conventions);
        if (c.refused || !c.norm) {
            r.band = QCoreApplication::translate("ClinicalMeasures", "not compared");
            r.note = c.reason;
            rows.push_back(r);
            continue;
        }
        // The norm in the value's own unit (the table's is cm², cm/s, Hz).
        auto shown = [&](double inTableUnit) {
            return significant(displayValue(inTableUnit * c.norm->to_si, m.unit, cm).value);
        };
        const auto& pc = c.norm->percentiles;
        auto at = [&](double percent) -> std::optional<double> {
            for (const auto& [p, v] : pc)
                if (p == percent) return v;
            return std::nullopt;
        };
        if (const auto p50 = at(50), p5 = at(5), p95 = at(95); p50 && p5 && p95)
            r.norm = QStringLiteral("%1 (%2–%3)").arg(shown(*p50), shown(*p5), shown(*p95));
        else
            r.norm = QStringLiteral("%1 ± %2").arg(shown(c.norm->mean), shown(c.norm->sd));
        r.bandKind = c.band;
        r.band = c.percentile ? QStringLiteral("%1 · %2").arg(bandText(c.band), percentileText(c))
                              : bandText(c.band);
        const QString group = normGroupName(c.group);
        if (c.percentile) {
            const double p = *c.percentile;
            r.note =
                c.beyondTable ? (p > 50 ? QCoreApplication::translate("ClinicalMeasures",
                                                                      "Higher than in 95 % of healthy %1.")
                                              .arg(group)
                                        : QCoreApplication::translate("ClinicalMeasures",
                                                                      "Lower than in 95 % of healthy %1.")
                                              .arg(group))
                : p >= 50
                    ? QCoreApplication::translate("ClinicalMeasures", "Higher than in %1 % of healthy %2.")
                          .arg(QLocale().toString(p, 'f', 0), group)
                    : QCoreApplication::translate("ClinicalMeasures", "Lower than in %1 % of healthy %2.")
                          .arg(QLocale().toString(100 - p, 'f', 0), group);
        }
        rows.push_back(r);
    }
    // A trunk IMU recorded alone (a phone export): no plate measure has a value; the trunk's sway
    // measures instead, which have no norms in the tables.
    const bool anyPlate = std::any_of(rows.begin(), rows.end(), [&](const ClinicalRow& r) {
        for (const StoredMeasure& m : measures)
            if (m.id == r.id) return m.value.has_value();
        return false;
    });
    if (!anyPlate) {
        std::vector<ClinicalRow> trunk;
        for (const std::string& id : trunkMeasureIds())
            for (const StoredMeasure& m : measures)
                if (m.id == id && m.value) {
                    ClinicalRow r;
                    r.id = m.id;
                    r.name = measureName(m.id);
                    const DisplayValue dv = displayValue(*m.value, m.unit, cm);
                    r.value = significant(dv.value);
                    r.unit = dv.unit;
                    r.band = QCoreApplication::translate("ClinicalMeasures", "not compared");
                    r.note = QCoreApplication::translate("ClinicalMeasures",
                                                         "Trunk sway from the IMU: the norm tables have no "
                                                         "trunk measures.");
                    trunk.push_back(r);
                }
        if (!trunk.empty()) return trunk;
    }
    return rows;
}

bool isLosTrial(const QString& protocol, const QString& condition) {
    return protocol == QLatin1String("limits-of-stability") || condition == QLatin1String("los");
}

QString latestDay(const std::vector<TrialRow>& trials) {
    QString day;
    for (const auto& t : trials) day = std::max(day, t.recorded_utc.left(10));
    return day;
}

SessionSummary sessionSummary(const std::vector<TrialRow>& trials, const QString& day) {
    SessionSummary s;
    s.day = day;
    // condition → measure → the trials' values
    std::map<QString, std::map<std::string, std::vector<double>>> values;
    for (const auto& t : trials) {
        if (t.recorded_utc.left(10) != day || t.status != QLatin1String("complete") ||
            t.review_status == QLatin1String("rejected") || t.condition.isEmpty() ||
            isLosTrial(t.protocol, t.condition))
            continue;
        const QJsonObject o = QJsonDocument::fromJson(t.summary_json.toUtf8()).object();
        for (auto it = o.begin(); it != o.end(); ++it)
            if (it.value().isDouble())
                values[t.condition][it.key().toStdString()].push_back(it.value().toDouble());
    }
    auto med = [&](const char* condition, const std::string& id) -> std::optional<double> {
        const auto c = values.find(QString::fromLatin1(condition));
        if (c == values.end()) return std::nullopt;
        const auto m = c->second.find(id);
        if (m == c->second.end() || m->second.empty()) return std::nullopt;
        return median(m->second);
    };
    auto ratio = [&](const char* name, const char* what, const char* num, const char* den, const char* id) {
        const auto a = med(num, id), b = med(den, id);
        if (a && b && *b > 0)
            s.quotients.push_back({QCoreApplication::translate("ClinicalMeasures", name),
                                   QCoreApplication::translate("ClinicalMeasures", what), id, *a / *b});
    };
    static const char* const romberg = QT_TRANSLATE_NOOP("ClinicalMeasures", "Romberg quotient");
    static const char* const rombergFoam = QT_TRANSLATE_NOOP("ClinicalMeasures", "Romberg quotient on foam");
    for (const char* id : {"cop.ellipse_area_95", "cop.mean_velocity"})
        ratio(romberg, QT_TRANSLATE_NOOP("ClinicalMeasures", "eyes closed / eyes open, firm"), "ec-firm",
              "eo-firm", id);
    for (const char* id : {"cop.ellipse_area_95", "cop.mean_velocity"})
        ratio(rombergFoam, QT_TRANSLATE_NOOP("ClinicalMeasures", "eyes closed / eyes open, foam"), "ec-foam",
              "eo-foam", id);
    // The mCTSIB's sensory ratios: only where the visit has the foam conditions too (with two firm
    // conditions alone, the "somatosensory ratio" would repeat the Romberg quotient).
    if (values.count(QStringLiteral("eo-foam")) || values.count(QStringLiteral("ec-foam"))) {
        ratio(QT_TRANSLATE_NOOP("ClinicalMeasures", "Somatosensory ratio"),
              QT_TRANSLATE_NOOP("ClinicalMeasures", "mCTSIB: eyes closed firm / eyes open firm"), "ec-firm",
              "eo-firm", "cop.mean_velocity");
        ratio(QT_TRANSLATE_NOOP("ClinicalMeasures", "Visual ratio"),
              QT_TRANSLATE_NOOP("ClinicalMeasures", "mCTSIB: eyes open foam / eyes open firm"), "eo-foam",
              "eo-firm", "cop.mean_velocity");
        ratio(QT_TRANSLATE_NOOP("ClinicalMeasures", "Vestibular ratio"),
              QT_TRANSLATE_NOOP("ClinicalMeasures", "mCTSIB: eyes closed foam / eyes open firm"), "ec-foam",
              "eo-firm", "cop.mean_velocity");
    }
    for (const QString& c : knownConditions())
        if (const auto es = med(c.toLatin1().constData(), "com.equilibrium_score"))
            s.equilibriumScores.emplace_back(conditionLabel(c), *es);
    return s;
}

QStringList SessionSummary::lines() const {
    QStringList out;
    for (const auto& q : quotients)
        out << QCoreApplication::translate("ClinicalMeasures", "%1 (%2), %3: %4")
                   .arg(q.name, q.ratio, measureName(q.measure), QLocale().toString(q.value, 'f', 2));
    for (const auto& [label, score] : equilibriumScores)
        out << QCoreApplication::translate("ClinicalMeasures", "Equilibrium score, %1: %2")
                   .arg(label, QLocale().toString(score, 'f', 1));
    return out;
}

}  // namespace swaylab
