#pragma once
// The JSON form of a result (the `analyze --json` contract).
#include <QJsonObject>
#include <QString>
#include <string>
#include <string_view>

#include "swaylab/core/analysis.h"

namespace swaylab {

/// {"input", "sha256", "software_version", "conventions", "subject", "quality", "measures"}.
QJsonObject trialResultJson(const QString& input, const QString& sha256, const TrialResult& r);
/// A text written by textJson() (results_text.h); anything else is a plain text (an older file's
/// English message).
Text textFromJson(const std::string& json);
/// SHA-256 (FIPS 180-4, by OpenSSL's libcrypto) of a file's bytes as lower-case hex, empty if
/// unreadable.
QString fileSha256(const QString& path);
/// The same of bytes in memory.
std::string sha256Hex(std::string_view bytes);

}  // namespace swaylab
