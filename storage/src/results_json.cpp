#include "swaylab/storage/results_json.h"

#include <openssl/evp.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include "swaylab/storage/results_text.h"

namespace swaylab {

QJsonObject trialResultJson(const QString& input, const QString& sha256, const TrialResult& r) {
    // The one JSON writer is results_text.cpp; Qt callers get its document as an object.
    const std::string text = trialResultJsonText(input.toStdString(), sha256.toStdString(), r, 0);
    return QJsonDocument::fromJson(QByteArray::fromStdString(text)).object();
}

namespace {
Text textFrom(const QJsonValue& v) {
    if (v.isString()) return Text(v.toString().toStdString());
    const QJsonObject o = v.toObject();
    Text t;
    t.code = o.value("code").toString().toStdString();
    for (const QJsonValue& a : o.value("args").toArray()) t.args.push_back(textFrom(a));
    return t;
}
}  // namespace

Text textFromJson(const std::string& json) {
    QJsonParseError err{};
    const QByteArray bytes = QByteArray::fromStdString(json);
    const QJsonDocument doc = QJsonDocument::fromJson("[" + bytes + "]", &err);
    if (err.error != QJsonParseError::NoError || !doc.isArray() || doc.array().size() != 1) return Text(json);
    const QJsonValue v = doc.array().at(0);
    return v.isObject() && v.toObject().contains("code") ? textFrom(v)
           : v.isString()                                ? textFrom(v)
                                                         : Text(json);
}

namespace {
// The digest in lower-case hex, or empty when OpenSSL fails.
std::string hex(const unsigned char* d, unsigned len) {
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (unsigned i = 0; i < len; ++i) out += digits[d[i] >> 4], out += digits[d[i] & 15];
    return out;
}
struct Sha256 {
    EVP_MD_CTX* ctx = EVP_MD_CTX_new();
    bool ok = ctx && EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr) == 1;
    ~Sha256() { EVP_MD_CTX_free(ctx); }
    void add(const void* p, std::size_t n) { ok = ok && EVP_DigestUpdate(ctx, p, n) == 1; }
    std::string finish() {
        unsigned char d[EVP_MAX_MD_SIZE];
        unsigned len = 0;
        ok = ok && EVP_DigestFinal_ex(ctx, d, &len) == 1;
        return ok ? hex(d, len) : std::string();
    }
};
}  // namespace

std::string sha256Hex(std::string_view bytes) {
    Sha256 h;
    h.add(bytes.data(), bytes.size());
    return h.finish();
}

QString fileSha256(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    Sha256 h;
    for (;;) {
        const QByteArray block = f.read(1 << 20);
        if (block.isEmpty()) break;
        h.add(block.constData(), static_cast<std::size_t>(block.size()));
    }
    if (f.error() != QFileDevice::NoError) return {};
    return QString::fromStdString(h.finish());
}

}  // namespace swaylab
