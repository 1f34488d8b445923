#include "swaylab/ui/norms.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace swaylab {

namespace {
[[noreturn]] void fail(const QString& path, const QString& where, const QString& what) {
    throw std::runtime_error(QStringLiteral("%1: %2: %3").arg(path, where, what).toStdString());
}
}  // namespace

QString normGroupName(const QString& id) {
    if (id == QLatin1String("young")) return QObject::tr("young adults");
    if (id == QLatin1String("old")) return QObject::tr("older adults");
    return id;
}

QString NormTable::groupFor(double age) const {
    for (const auto& g : groups)
        if (age >= g.age_min && age < g.age_max) return g.id;
    return {};
}

const NormEntry* NormTable::find(const QString& group, const QString& condition,
                                 const QString& measure) const {
    for (const auto& e : entries)
        if (e.group == group && e.condition == condition && e.measure == measure) return &e;
    return nullptr;
}

bool NormTable::hasNorms(const QString& measure) const {
    return std::any_of(entries.begin(), entries.end(),
                       [&](const NormEntry& e) { return e.measure == measure; });
}

NormTable loadNormTable(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) fail(path, "open", f.errorString());
    QJsonParseError err{};
    const QJsonObject o = QJsonDocument::fromJson(f.readAll(), &err).object();
    if (err.error != QJsonParseError::NoError)
        fail(path, QStringLiteral("byte %1").arg(err.offset), err.errorString());
    if (o.value("format").toString() != QLatin1String("swaylab-norms"))
        fail(path, "root", "\"format\" must be \"swaylab-norms\"");
    NormTable t;
    t.id = o.value("id").toString();
    t.name = o.value("name").toString();
    t.citation = o.value("citation").toString();
    if (t.citation.isEmpty()) fail(path, "root", "a norms table needs its \"citation\"");
    t.statistic = o.value("statistic").toString();
    t.groupNote = o.value("group_note").toString();
    t.preset = o.value("conventions_preset").toString();
    if (t.preset.isEmpty())
        fail(path, "root", "\"conventions_preset\" is required (the conventions of the norms)");
    for (const auto& gv : o.value("groups").toArray()) {
        const QJsonObject g = gv.toObject();
        t.groups.push_back({g.value("id").toString(), g.value("label").toString(),
                            g.value("age_min").toDouble(0), g.value("age_max").toDouble(200)});
    }
    const QJsonObject units = o.value("units").toObject();
    const QJsonArray table = o.value("table").toArray();
    for (int i = 0; i < table.size(); ++i) {
        const QJsonObject row = table.at(i).toObject();
        const QJsonObject ms = row.value("measures").toObject();
        for (auto it = ms.begin(); it != ms.end(); ++it) {
            const QJsonObject u = units.value(it.key()).toObject();
            if (u.isEmpty())
                fail(path, QStringLiteral("table[%1]").arg(i),
                     QStringLiteral("no unit for %1").arg(it.key()));
            NormEntry e;
            e.group = row.value("group").toString();
            e.condition = row.value("condition").toString();
            e.measure = it.key();
            e.mean = it.value().toObject().value("mean").toDouble(NAN);
            e.sd = it.value().toObject().value("sd").toDouble(NAN);
            if (!(e.sd > 0) || !std::isfinite(e.mean))
                fail(path, QStringLiteral("table[%1].%2").arg(i).arg(it.key()),
                     "mean and a positive sd are required");
            const QJsonObject pct = it.value().toObject().value("percentiles").toObject();
            for (auto pit = pct.begin(); pit != pct.end(); ++pit) {
                bool ok = false;
                const double at = pit.key().mid(1).toDouble(&ok);
                if (!ok || !pit.key().startsWith('p') || !pit.value().isDouble())
                    fail(path, QStringLiteral("table[%1].%2.percentiles").arg(i).arg(it.key()),
                         "expected \"p<percent>\": value pairs such as \"p25\": 1.126");
                e.percentiles.emplace_back(at, pit.value().toDouble());
            }
            std::sort(e.percentiles.begin(), e.percentiles.end());
            for (std::size_t k = 1; k < e.percentiles.size(); ++k)
                if (!(e.percentiles[k].second >= e.percentiles[k - 1].second))
                    fail(path, QStringLiteral("table[%1].%2.percentiles").arg(i).arg(it.key()),
                         "percentile values must not decrease");
            e.unit = u.value("unit").toString();
            e.to_si = u.value("to_si").toDouble(1.0);
            t.entries.push_back(e);
        }
    }
    return t;
}

std::vector<NormTable> builtinNormTables() {
    std::vector<NormTable> out;
    for (const char* f : {":/norms/bds2016.json", ":/norms/pds2017.json"})
        out.push_back(loadNormTable(QString::fromLatin1(f)));
    return out;
}

double normalCdf(double z) {
    return 0.5 * std::erfc(-z / std::sqrt(2.0));
}

QString bandText(NormBand b) {
    switch (b) {
        case NormBand::Typical:
            return QObject::tr("within norms");
        case NormBand::Borderline:
            return QObject::tr("borderline");
        case NormBand::Outside:
            return QObject::tr("above norms");
        case NormBand::BelowTypical:
            return QObject::tr("below norms");
    }
    return {};
}

QString percentileMethodText(PercentileMethod m) {
    return m == PercentileMethod::SubjectPercentiles ? QObject::tr("the norm subjects' percentiles")
                                                     : QObject::tr("log-normal from mean ± SD");
}

QString percentileText(const NormComparison& c, bool withMethod) {
    if (!c.percentile) return {};
    QString t = c.beyondTable ? (*c.percentile <= 50 ? QStringLiteral("< P%1") : QStringLiteral("> P%1"))
                                    .arg(*c.percentile, 0, 'f', 0)
                              : QStringLiteral("P%1").arg(*c.percentile, 0, 'f', 0);
    if (withMethod) t += QStringLiteral(" (%1)").arg(percentileMethodText(c.method));
    return t;
}

QStringList conventionDifferences(const std::vector<std::pair<std::string, std::string>>& recorded,
                                  const std::string& preset) {
    QStringList out;
    Conventions c;
    try {
        c = Conventions::fromPreset(preset);
    } catch (const std::exception& e) {
        return {QString::fromStdString(e.what())};
    }
    Conventions r;
    try {
        r = Conventions::fromDescription(recorded);
    } catch (const std::exception& e) {
        return {QString::fromStdString(e.what())};
    }
    if (r.sameMeasureConventions(c)) return {};
    const auto want = c.describe();
    for (const auto& [k, v] : recorded) {
        for (const auto& [wk, wv] : want)
            if (wk == k && wv != v && k != "preset")
                out << QStringLiteral("%1: %2 ≠ %3")
                           .arg(QString::fromStdString(k), QString::fromStdString(v),
                                QString::fromStdString(wv));
    }
    if (out.isEmpty())
        out << QObject::tr("the conventions differ from preset %1").arg(QString::fromStdString(preset));
    return out;
}

NormComparison compareWithNorms(const NormTable& t, const QString& measure, double valueSi, double ageYears,
                                const QString& condition,
                                const std::vector<std::pair<std::string, std::string>>& conventions) {
    NormComparison c;
    const QStringList diff = conventionDifferences(conventions, t.preset.toStdString());
    if (!diff.isEmpty()) {
        c.refused = true;
        c.reason = QObject::tr(
                       "not compared: the trial was analysed with other conventions than the norms "
                       "(%1 preset): %2")
                       .arg(t.preset, diff.join("; "));
        return c;
    }
    c.group = t.groupFor(ageYears);
    if (c.group.isEmpty()) {
        c.refused = true;
        c.reason = QObject::tr("no age group of %1 for age %2").arg(t.name).arg(ageYears);
        return c;
    }
    const NormEntry* found = t.find(c.group, condition, measure);
    if (found) c.norm = *found;
    if (!c.norm) {
        c.refused = true;
        c.reason = QObject::tr("%1 has no norm for %2 in condition %3").arg(t.name, measure, condition);
        return c;
    }
    const double x = valueSi / c.norm->to_si;
    c.z = (x - c.norm->mean) / c.norm->sd;
    const auto& q = c.norm->percentiles;
    if (q.size() >= 2) {
        // Linear between the tabulated percentiles; beyond them, the outermost one with a flag.
        c.method = PercentileMethod::SubjectPercentiles;
        if (x <= q.front().second) {
            c.percentile = q.front().first, c.beyondTable = x < q.front().second;
        } else if (x >= q.back().second) {
            c.percentile = q.back().first, c.beyondTable = x > q.back().second;
        } else {
            for (std::size_t k = 1; k < q.size(); ++k)
                if (x <= q[k].second) {
                    const double u = (x - q[k - 1].second) / (q[k].second - q[k - 1].second);
                    c.percentile = q[k - 1].first + u * (q[k].first - q[k - 1].first);
                    break;
                }
        }
    } else if (c.norm->mean > 0 && x > 0) {
        // Log-normal with the table's mean m and SD s: σ² = ln(1 + s²/m²), μ = ln m − σ²/2.
        c.method = PercentileMethod::LogNormal;
        const double s2 = std::log(1.0 + (c.norm->sd * c.norm->sd) / (c.norm->mean * c.norm->mean));
        c.percentile = 100.0 * normalCdf((std::log(x) - (std::log(c.norm->mean) - 0.5 * s2)) / std::sqrt(s2));
    } else {
        c.percentile = 100.0 * normalCdf(*c.z);
    }
    const double pc = *c.percentile;
    c.band = pc > 95 || (c.beyondTable && pc >= 95) ? NormBand::Outside
             : pc > 75                              ? NormBand::Borderline
             : pc < 5 || (c.beyondTable && pc <= 5) ? NormBand::BelowTypical
                                                    : NormBand::Typical;
    return c;
}

}  // namespace swaylab
