#pragma once
// Clinical test protocols, defined as data in resources/protocols/protocols.json (compiled into
// the application as :/protocols/protocols.json; a user file of the same format can replace it).
#include <QString>
#include <QStringList>
#include <vector>

namespace swaylab {

struct ProtocolCondition {
    QString id;     // stored with the trial; matches the norms (eo-firm, ec-firm, ...)
    QString label;  // shown to the clinician
    QString surface, vision, stance;
    QString instructions;  // shown to the patient (and spoken when speech is on)
    QString simModel;      // simulator condition model for demonstrations
};

struct LosSettings {
    double target_percent = 100.0;  // % of the theoretical limits
    double lead_s = 2.0;            // quiet stance before the first cue [s]
    double window_s = 8.0;          // time allowed per target [s]
    double return_s = 3.0;          // back to the centre before the next cue [s]
};

struct Protocol {
    QString id, name, description;
    bool los = false;          // limits-of-stability protocol (targets instead of quiet stance)
    double duration_s = 30.0;  // per trial [s] (LOS: derived from the targets)
    int repetitions = 1;
    bool randomize = false;  // shuffle the conditions within each repetition
    bool checkStepOff = true, checkFootLift = true;
    LosSettings losSettings;
    std::vector<ProtocolCondition> conditions;
    /// LOS trial length: lead + 8 × (window + return) [s].
    double trialSeconds() const;
};

/// One trial of a protocol run, in order.
struct ProtocolStep {
    ProtocolCondition condition;
    int repetition = 1;
};

/// A battery: protocols run one after another for one patient in one sitting (e.g. a fall-risk
/// screen: mCTSIB, then the limits of stability), defined in the same file under "batteries".
struct Battery {
    QString id, name, description;
    QStringList protocols;  // protocol ids, in order
};

/// Parses a protocol file; throws std::runtime_error naming the file, the protocol and the field.
std::vector<Protocol> loadProtocols(const QString& path = QStringLiteral(":/protocols/protocols.json"));
/// The batteries of a protocol file (none when it has no "batteries"); throws std::runtime_error
/// naming the file, the battery and the field, also for a protocol id the file does not define.
std::vector<Battery> loadBatteries(const QString& path = QStringLiteral(":/protocols/protocols.json"));
/// The protocols a run names, in order: a battery id, or protocol ids separated by commas
/// ("romberg,limits-of-stability"); batteries inside a list are expanded. Empty, with `error` set
/// (naming the unknown id and the known ones), when an id is neither.
QStringList expandProtocolList(const QString& spec, const std::vector<Protocol>& protocols,
                               const std::vector<Battery>& batteries, QString* error = nullptr);
/// A protocol id in words, in the user's language: the built-in protocol's (or battery's) name,
/// "imported" for an import, no protocol → "no protocol"; an unknown id as it is.
QString protocolLabel(const QString& id);
/// The trials of a run: repetitions × conditions, each block shuffled with `seed` when randomised.
std::vector<ProtocolStep> protocolSteps(const Protocol& p, unsigned seed);

}  // namespace swaylab
