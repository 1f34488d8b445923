#include "swaylab/ui/measure_text.h"

#include <QCoreApplication>
#include <QLocale>
#include <QRegularExpression>
#include <QStringList>
#include <algorithm>
#include <map>
#include <vector>

#include "swaylab/core/measure_catalog.h"
#include "swaylab/core/quality.h"

namespace swaylab {

QString dateInWords(const QDate& d) {
    if (!d.isValid()) return {};
    QString f = QLocale().dateFormat(QLocale::LongFormat);
    f.remove(QRegularExpression(QStringLiteral("dddd[,]?\\s*")));
    return QLocale().toString(d, f.trimmed());
}

QString localNumber(double v, char format, int precision) {
    QLocale l;
    l.setNumberOptions(QLocale::OmitGroupSeparator);
    return l.toString(v, format, precision);
}

namespace {
// A number as core wrote it ("26.58", "100", "-0.125") in the locale's format, with as many
// decimals; anything else (a word, an exponent) unchanged.
QString localisedArgument(const QString& a) {
    bool isNumber = !a.isEmpty();
    for (qsizetype i = 0; i < a.size() && isNumber; ++i)
        isNumber = a[i].isDigit() || (a[i] == '-' && i == 0) || (a[i] == '.' && i > 0 && a.count('.') == 1);
    if (!isNumber || a.endsWith('.')) return a;
    const qsizetype dot = a.indexOf('.');
    if (dot < 0) return QLocale().toString(a.toLongLong());
    return localNumber(a.toDouble(), 'f', static_cast<int>(a.size() - dot - 1));
}
}  // namespace

QString qualityText(const Text& t) {
    if (t.code.empty()) return QString::fromStdString(t.value);  // no code: as stored
    const char* english = englishTemplate(t.code);
    if (!english) return QString::fromStdString(t.english());  // another version's code
    const QString tpl = QCoreApplication::translate("Quality", english);
    // Substitute all at once (an argument may itself contain "%2"): a coded argument translated, a
    // number in the locale's format.
    QString out;
    for (qsizetype i = 0; i < tpl.size(); ++i) {
        if (tpl[i] == '%' && i + 1 < tpl.size() && tpl[i + 1] >= '1' && tpl[i + 1] <= '9') {
            const auto k = static_cast<std::size_t>(tpl[i + 1].unicode() - '1');
            if (k < t.args.size())
                out += t.args[k].code.empty() ? localisedArgument(QString::fromStdString(t.args[k].value))
                                              : qualityText(t.args[k]);
            ++i;
        } else {
            out += tpl[i];
        }
    }
    return out;
}

namespace {
// The translated label of `key` in `labels` (texts marked in `context`), else the key itself.
QString labelOf(const std::map<QString, const char*>& labels, const QString& key, const char* context) {
    const auto it = labels.find(key);
    return it == labels.end() ? key : QCoreApplication::translate(context, it->second);
}
}  // namespace

namespace {
const std::map<QString, const char*>& conditionLabels() {
    static const std::map<QString, const char*> labels = {
        {"eo-firm", QT_TRANSLATE_NOOP("Report", "Eyes open, firm surface")},
        {"ec-firm", QT_TRANSLATE_NOOP("Report", "Eyes closed, firm surface")},
        {"eo-foam", QT_TRANSLATE_NOOP("Report", "Eyes open, foam surface")},
        {"ec-foam", QT_TRANSLATE_NOOP("Report", "Eyes closed, foam surface")},
        {"tandem-eo", QT_TRANSLATE_NOOP("Report", "Tandem stance, eyes open")},
        {"single-leg-left", QT_TRANSLATE_NOOP("Report", "Single-leg stance, left")},
        {"single-leg-right", QT_TRANSLATE_NOOP("Report", "Single-leg stance, right")},
        {"los", QT_TRANSLATE_NOOP("Report", "Limits of stability")}};
    return labels;
}
}  // namespace

QString conditionLabel(const QString& c) {
    if (c.isEmpty()) return QCoreApplication::translate("Report", "No condition");
    return labelOf(conditionLabels(), c, "Report");
}

QStringList knownConditions() {
    QStringList ids;
    for (const auto& [id, label] : conditionLabels()) ids << id;
    // The order a clinician expects: eyes open before closed, firm before foam.
    const QStringList order = {"eo-firm",   "ec-firm",         "eo-foam",          "ec-foam",
                               "tandem-eo", "single-leg-left", "single-leg-right", "los"};
    std::sort(ids.begin(), ids.end(),
              [&](const QString& a, const QString& b) { return order.indexOf(a) < order.indexOf(b); });
    return ids;
}

QString termLabel(const QString& term) {
    static const std::map<QString, const char*> labels = {
        {"complete", QT_TRANSLATE_NOOP("Review", "complete")},
        {"aborted", QT_TRANSLATE_NOOP("Review", "aborted")},
        {"recovered", QT_TRANSLATE_NOOP("Review", "recovered after a crash")},
        {"flagged", QT_TRANSLATE_NOOP("Review", "flagged")},
        {"incomplete", QT_TRANSLATE_NOOP("Review", "incomplete")},
        {"pending", QT_TRANSLATE_NOOP("Review", "pending")},
        {"accepted", QT_TRANSLATE_NOOP("Review", "accepted")},
        {"rejected", QT_TRANSLATE_NOOP("Review", "rejected")},
        {"import", QT_TRANSLATE_NOOP("Review", "imported")},
        {"prediction", QT_TRANSLATE_NOOP("Review", "prediction")},  // the ellipse conventions
        {"confidence", QT_TRANSLATE_NOOP("Review", "confidence")},
        {"chi2", QT_TRANSLATE_NOOP("Review", "χ²")}};
    return labelOf(labels, term, "Review");
}

QString measureName(const std::string& id) {
    const MeasureId m = parseMeasureId(id);
    const MeasureInfo* info = measureInfo(id);
    const QString name = info ? QCoreApplication::translate("Measures", info->label)
                              : QString::fromStdString(m.name).replace('_', ' ');
    QString sig = QString::fromStdString(m.signal).toUpper();
    if (m.signal.rfind("com_", 0) == 0)
        sig = QStringLiteral("COM (%1)").arg(comMethodLabel(m.signal.substr(4)));
    if (m.signal == "imu") sig = QStringLiteral("IMU");
    if (m.signal == "los") sig = QStringLiteral("LOS %1:").arg(losDirectionLabel(m.direction));
    QString out = sig.isEmpty() ? name : sig + ' ' + name;
    if (!m.axis.empty()) out += QStringLiteral(" (%1)").arg(QString::fromStdString(m.axis).toUpper());
    return out;
}

QString comMethodLabel(const std::string& method) {
    static const std::map<std::string, const char*> labels = {
        {"ip_filter", QT_TRANSLATE_NOOP("Measures", "pendulum filter")},
        {"zero_point", QT_TRANSLATE_NOOP("Measures", "zero-point integration")},
        {"instantaneous", QT_TRANSLATE_NOOP("Measures", "instantaneous")},
        {"lowpass", QT_TRANSLATE_NOOP("Measures", "low-pass COP")},
        {"imu", QT_TRANSLATE_NOOP("Measures", "trunk IMU")}};
    const auto it = labels.find(method);
    return it == labels.end() ? QString::fromStdString(method)
                              : QCoreApplication::translate("Measures", it->second);
}

QString losDirectionLabel(const std::string& direction) {
    static const std::map<std::string, const char*> labels = {
        {"forward", QT_TRANSLATE_NOOP("Measures", "Forward")},
        {"forward_right", QT_TRANSLATE_NOOP("Measures", "Forward right")},
        {"right", QT_TRANSLATE_NOOP("Measures", "Right")},
        {"backward_right", QT_TRANSLATE_NOOP("Measures", "Backward right")},
        {"backward", QT_TRANSLATE_NOOP("Measures", "Backward")},
        {"backward_left", QT_TRANSLATE_NOOP("Measures", "Backward left")},
        {"left", QT_TRANSLATE_NOOP("Measures", "Left")},
        {"forward_left", QT_TRANSLATE_NOOP("Measures", "Forward left")}};
    const auto it = labels.find(direction);
    return it == labels.end() ? QString::fromStdString(direction).replace('_', ' ')
                              : QCoreApplication::translate("Measures", it->second);
}

QString flagPlaces(const std::vector<TimeSpan>& spans) {
    QStringList at;
    const QLocale loc;
    for (std::size_t i = 0; i < spans.size() && i < 3; ++i) {
        const TimeSpan& sp = spans[i];
        at << (sp.end_s - sp.start_s < 0.1
                   ? QCoreApplication::translate("Quality", "%1 s").arg(loc.toString(sp.start_s, 'f', 1))
                   : QCoreApplication::translate("Quality", "%1–%2 s")
                         .arg(loc.toString(sp.start_s, 'f', 1), loc.toString(sp.end_s, 'f', 1)));
    }
    if (spans.size() > 3) at << QStringLiteral("…");
    return at.join(QStringLiteral(", "));
}

QString flagWhere(const std::string& id, const std::vector<TimeSpan>& spans) {
    if (spans.empty()) return {};
    return (id == "segment_analysed" ? QCoreApplication::translate("Quality", "left out: %1")
                                     : QCoreApplication::translate("Quality", "at %1"))
        .arg(flagPlaces(spans));
}

QString flagWithPlaces(const std::string& id, const QString& message, const std::vector<TimeSpan>& spans) {
    if (spans.empty()) return QCoreApplication::translate("Quality", "⚠ %1").arg(message);
    return QCoreApplication::translate("Quality", "⚠ %1 (%2)").arg(message, flagWhere(id, spans));
}

DisplayValue displayValue(double si, const std::string& unit, bool cm) {
    const double L = cm ? 100.0 : 1000.0;
    const QString l = cm ? QStringLiteral("cm") : QStringLiteral("mm");
    if (unit == "m") return {si * L, l};
    if (unit == "m^2") return {si * L * L, l + QStringLiteral("²")};
    if (unit == "m/s") return {si * L, l + QStringLiteral("/s")};
    if (unit == "m^2/s") return {si * L * L, l + QStringLiteral("²/s")};
    if (unit == "m^2/Hz") return {si * L * L, l + QStringLiteral("²/Hz")};
    if (unit == "1/m") return {si / L, QStringLiteral("1/") + l};
    if (unit == "rad") return {si * 180.0 / 3.14159265358979323846, QStringLiteral("°")};
    if (unit == "rad/s") return {si * 180.0 / 3.14159265358979323846, QStringLiteral("°/s")};
    if (unit == "1") return {si, QString()};
    return {si, QString::fromStdString(unit)};
}

}  // namespace swaylab
