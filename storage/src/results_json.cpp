#include "swaylab/storage/results_json.h"

#include <QCryptographicHash>
#include <QFile>
#include <QJsonArray>

#include "swaylab/core/version.h"

namespace swaylab {

QJsonObject trialResultJson(const QString& input, const QString& sha256, const TrialResult& r) {
    QJsonObject conv;
    for (const auto& [k, v] : r.conventions.describe())
        conv[QString::fromStdString(k)] = QString::fromStdString(v);
    QJsonObject subject;
    for (const auto& [k, v] : r.subject) {
        bool ok = false;
        const double d = QString::fromStdString(v).toDouble(&ok);
        subject[QString::fromStdString(k)] = ok ? QJsonValue(d) : QJsonValue(QString::fromStdString(v));
    }
    if (r.pendulum) {
        subject["com_height_m"] = r.pendulum->d_m;
        subject["k_ap_per_s2"] = r.pendulum->k_ap();
        subject["k_ml_per_s2"] = r.pendulum->k_ml();
    }
    QJsonArray quality;
    for (const auto& f : r.quality.flags) {
        QJsonObject q;
        q["id"] = QString::fromStdString(f.id);
        q["severity"] = toString(f.severity);
        q["count"] = static_cast<qint64>(f.count);
        q["first_time_s"] = f.first_time;
        q["message"] = QString::fromStdString(f.message);
        quality.append(q);
    }
    QJsonObject measures;
    for (const auto& [id, m] : r.measures.items()) {
        QJsonObject o;
        if (m.value) {
            o["value"] = *m.value;
            o["unit"] = QString::fromStdString(m.unit);
            measures[QString::fromStdString(id)] = o;
        } else {
            o["value"] = QJsonValue::Null;
            o["unit"] = QString::fromStdString(m.unit);
            o["reason"] = QString::fromStdString(m.reason);
            measures[QString::fromStdString(id)] = o;
        }
    }
    QJsonObject t;
    t["input"] = input;
    t["sha256"] = sha256;
    t["software_version"] = QString::fromLatin1(kVersion);
    t["conventions"] = conv;
    t["subject"] = subject;
    t["quality"] = quality;
    t["measures"] = measures;
    return t;
}

QString fileSha256(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QCryptographicHash h(QCryptographicHash::Sha256);
    h.addData(&f);
    return QString::fromLatin1(h.result().toHex());
}

}  // namespace swaylab
