#include "swaylab/ui/protocol.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QMutex>
#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>

namespace swaylab {

double Protocol::trialSeconds() const {
    if (!los) return duration_s;
    return losSettings.lead_s + 8.0 * (losSettings.window_s + losSettings.return_s);
}

namespace {
[[noreturn]] void fail(const QString& path, const QString& where, const QString& what) {
    throw std::runtime_error(QStringLiteral("%1: %2: %3").arg(path, where, what).toStdString());
}
QString text(const QJsonObject& o, const char* key, const QString& path, const QString& where,
             bool required) {
    // The user's language first (name@it), then the English text.
    const QString lang = QLocale().name().left(2);
    if (lang != QLatin1String("en")) {
        const QJsonValue t = o.value(QLatin1String(key) + QLatin1Char('@') + lang);
        if (t.isString() && !t.toString().isEmpty()) return t.toString();
    }
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) {
        if (required) fail(path, where, QStringLiteral("missing \"%1\" (text expected)").arg(key));
        return {};
    }
    if (!v.isString()) fail(path, where, QStringLiteral("\"%1\" must be text").arg(key));
    return v.toString();
}
double number(const QJsonObject& o, const char* key, double def, double lo, double hi, const QString& path,
              const QString& where) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined()) return def;
    if (!v.isDouble()) fail(path, where, QStringLiteral("\"%1\" must be a number").arg(key));
    const double x = v.toDouble();
    if (!(x >= lo && x <= hi))
        fail(path, where, QStringLiteral("\"%1\" = %2 is outside %3–%4").arg(key).arg(x).arg(lo).arg(hi));
    return x;
}

QJsonObject protocolFile(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) fail(path, QStringLiteral("open"), f.errorString());
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &err);
    if (err.error != QJsonParseError::NoError)
        fail(path, QStringLiteral("byte %1").arg(err.offset), err.errorString());
    const QJsonObject root = doc.object();
    if (root.value("format").toString() != QLatin1String("swaylab-protocols"))
        fail(path, QStringLiteral("root"), QStringLiteral("\"format\" must be \"swaylab-protocols\""));
    return root;
}
}  // namespace

std::vector<Protocol> loadProtocols(const QString& path) {
    const QJsonObject root = protocolFile(path);
    std::vector<Protocol> out;
    const QJsonArray arr = root.value("protocols").toArray();
    for (int i = 0; i < arr.size(); ++i) {
        const QJsonObject o = arr.at(i).toObject();
        const QString where = QStringLiteral("protocols[%1]").arg(i);
        Protocol p;
        p.id = text(o, "id", path, where, true);
        const QString w = QStringLiteral("protocol \"%1\"").arg(p.id);
        p.name = text(o, "name", path, w, true);
        p.description = text(o, "description", path, w, false);
        p.los = o.value("kind").toString() == QLatin1String("los");
        p.duration_s = number(o, "duration_s", 30.0, 5.0, 600.0, path, w);
        p.repetitions = static_cast<int>(number(o, "repetitions", 1, 1, 10, path, w));
        p.randomize = o.value("randomize").toBool(false);
        const QJsonObject checks = o.value("checks").toObject();
        p.checkStepOff = checks.value("step_off").toBool(true);
        p.checkFootLift = checks.value("foot_lift").toBool(true);
        if (p.los) {
            const QJsonObject l = o.value("los").toObject();
            p.losSettings.target_percent = number(l, "target_percent", 100, 25, 120, path, w);
            p.losSettings.lead_s = number(l, "lead_s", 2, 0.5, 30, path, w);
            p.losSettings.window_s = number(l, "window_s", 8, 2, 30, path, w);
            p.losSettings.return_s = number(l, "return_s", 3, 1, 30, path, w);
        }
        const QJsonArray conds = o.value("conditions").toArray();
        if (conds.isEmpty()) fail(path, w, QStringLiteral("\"conditions\" must list at least one condition"));
        for (int j = 0; j < conds.size(); ++j) {
            const QJsonObject c = conds.at(j).toObject();
            const QString cw = QStringLiteral("%1, conditions[%2]").arg(w).arg(j);
            ProtocolCondition pc;
            pc.id = text(c, "id", path, cw, true);
            pc.label = text(c, "label", path, cw, true);
            pc.surface = text(c, "surface", path, cw, false);
            pc.vision = text(c, "vision", path, cw, false);
            pc.stance = text(c, "stance", path, cw, false);
            pc.instructions = text(c, "instructions", path, cw, true);
            pc.simModel = text(c, "sim_model", path, cw, false);
            if (pc.simModel.isEmpty()) pc.simModel = QStringLiteral("eo-firm");
            p.conditions.push_back(pc);
        }
        out.push_back(p);
    }
    if (out.empty()) fail(path, QStringLiteral("root"), QStringLiteral("no protocols"));
    return out;
}

std::vector<Battery> loadBatteries(const QString& path) {
    const QJsonObject root = protocolFile(path);
    const std::vector<Protocol> protocols = loadProtocols(path);
    std::vector<Battery> out;
    const QJsonArray arr = root.value("batteries").toArray();
    for (int i = 0; i < arr.size(); ++i) {
        const QJsonObject o = arr.at(i).toObject();
        Battery b;
        b.id = text(o, "id", path, QStringLiteral("batteries[%1]").arg(i), true);
        const QString w = QStringLiteral("battery \"%1\"").arg(b.id);
        for (const auto& p : protocols)
            if (p.id == b.id) fail(path, w, QStringLiteral("a protocol has the same id"));
        b.name = text(o, "name", path, w, true);
        b.description = text(o, "description", path, w, false);
        const QJsonArray list = o.value("protocols").toArray();
        if (list.isEmpty()) fail(path, w, QStringLiteral("\"protocols\" must list at least one protocol id"));
        for (const QJsonValue& v : list) {
            const QString id = v.toString();
            if (std::none_of(protocols.begin(), protocols.end(),
                             [&](const Protocol& p) { return p.id == id; }))
                fail(path, w, QStringLiteral("\"%1\" is not a protocol of this file").arg(id));
            b.protocols << id;
        }
        out.push_back(b);
    }
    return out;
}

QStringList expandProtocolList(const QString& spec, const std::vector<Protocol>& protocols,
                               const std::vector<Battery>& batteries, QString* error) {
    QStringList out;
    for (const QString& raw : spec.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        const QString id = raw.trimmed();
        if (std::any_of(protocols.begin(), protocols.end(), [&](const Protocol& p) { return p.id == id; })) {
            out << id;
            continue;
        }
        const auto b =
            std::find_if(batteries.begin(), batteries.end(), [&](const Battery& x) { return x.id == id; });
        if (b != batteries.end()) {
            out << b->protocols;
            continue;
        }
        if (error) {
            QStringList known;
            for (const auto& p : protocols) known << p.id;
            for (const auto& x : batteries) known << x.id;
            *error = QStringLiteral("no protocol or battery \"%1\" (known: %2)").arg(id, known.join(", "));
        }
        return {};
    }
    if (out.isEmpty() && error) *error = QStringLiteral("no protocol given");
    return out;
}

QString protocolLabel(const QString& id) {
    if (id.isEmpty()) return QCoreApplication::translate("Review", "no protocol");
    if (id == QLatin1String("import")) return QCoreApplication::translate("Review", "imported");
    // The built-in file, read once per language (its names come in the language of the locale).
    static QMutex mutex;
    static std::map<QString, std::map<QString, QString>> byLanguage;
    const QMutexLocker lock(&mutex);
    auto& names = byLanguage[QLocale().name()];
    if (names.empty()) {
        try {
            for (const Protocol& p : loadProtocols()) names[p.id] = p.name;
            for (const Battery& b : loadBatteries()) names[b.id] = b.name;
        } catch (const std::exception&) {
            names[QString()] = QString();  // unreadable: do not try again
        }
    }
    const auto it = names.find(id);
    return it != names.end() && !it->second.isEmpty() ? it->second : id;
}

std::vector<ProtocolStep> protocolSteps(const Protocol& p, unsigned seed) {
    std::vector<ProtocolStep> steps;
    std::mt19937 rng(seed);
    for (int r = 1; r <= p.repetitions; ++r) {
        std::vector<ProtocolCondition> block = p.conditions;
        if (p.randomize) std::shuffle(block.begin(), block.end(), rng);
        for (auto& c : block) steps.push_back({c, r});
    }
    return steps;
}

}  // namespace swaylab
