#include "cli_commands.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli_args.h"
#include "cli_common.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/errors.h"
#include "swaylab/core/simulation.h"
#include "swaylab/core/version.h"
#include "swaylab/devices/device_registry.h"
#include "swaylab/devices/reader.h"
#include "swaylab/devices/serial_device.h"
#include "swaylab/devices/simulator_device.h"
#include "swaylab/devices/wbb_device.h"
#include "swaylab/storage/exports.h"
#include "swaylab/storage/journal.h"
#include "swaylab/storage/results_json.h"
#include "swaylab/storage/study.h"
#include "swaylab/storage/trial_file.h"
#include "swaylab/ui/protocol.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QEventLoop>
#include <QTimer>
#include <csignal>

namespace swaylab::cli {
namespace {

SimulationParams simulationFrom(const Parsed& p) {
    SimulationParams s;
    if (auto v = p.number("duration")) s.duration_s = *v;
    if (auto v = p.number("fp-rate")) s.fp_rate_hz = *v;
    if (auto v = p.number("imu-rate")) s.imu_rate_hz = *v;
    if (auto v = p.number("height-cm")) s.height_m = *v / 100.0;
    if (auto v = p.number("mass-kg")) s.mass_kg = *v;
    if (auto v = p.number("seed")) {
        if (*v < 0 || *v != std::floor(*v)) throw UsageError("--seed: expected a non-negative integer");
        s.seed = static_cast<std::uint64_t>(*v);
    }
    if (auto v = p.get("condition")) s.condition = *v;
    if (p.has("no-imu")) s.imu = false;
    if (p.has("load-cells")) s.load_cells = true;
    try {
        s.validate();
    } catch (const AnalysisError& e) {
        throw UsageError(e.what());
    }
    return s;
}

// SIGINT / SIGTERM ask a long command (record, batch) to stop cleanly; installed on first use.
volatile std::sig_atomic_t gStopSignal = 0;
extern "C" void onStopSignal(int) {
    gStopSignal = 1;
}
bool stopRequested() {
    static const bool installed = [] {
        std::signal(SIGINT, onStopSignal);
        std::signal(SIGTERM, onStopSignal);
        return true;
    }();
    (void)installed;
    return gStopSignal != 0;
}

}  // namespace

std::unique_ptr<Study> openStudy(const QString& dir) {
    auto s = std::make_unique<Study>(dir);
    for (const QString& problem : s->journalProblems())
        std::fprintf(stderr, "swaylab-cli: %s\n", printable(problem).c_str());
    return s;
}

Patient findPatient(const Study& study, const std::string& command, const std::string& value) {
    const QString v = QString::fromStdString(value);
    std::optional<Patient> found;
    for (const Patient& pt : study.listPatients(v))  // MRN prefix: the MRN itself among them
        if (!pt.mrn.isEmpty() && pt.mrn == v) {
            if (found)
                throw std::runtime_error(command + ": MRN " + value + " belongs to patients " +
                                         std::to_string(found->id) + " and " + std::to_string(pt.id) +
                                         ": give the id");
            found = pt;
        }
    if (found) return *found;
    bool ok = false;
    const qint64 id = v.toLongLong(&ok);
    if (ok)
        if (auto pt = study.patient(id)) return *pt;
    throw std::runtime_error(command + ": no patient with MRN or id '" + value + "'");
}

int cmdSimulate(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts(
            "Usage: swaylab-cli simulate --out T.h5 [--duration S] [--fp-rate HZ] [--imu-rate HZ]\n"
            "                            [--height-cm H] [--mass-kg M] [--seed N]\n"
            "                            [--condition eo-firm|ec-firm|eo-foam|ec-foam] [--no-imu] "
            "[--load-cells]\n"
            "Writes a simulated quiet-stance trial (plate, optional board and trunk IMU, ground truth).\n"
            "Defaults: 60 s, plate 100 Hz, IMU 100 Hz, 170 cm, 70 kg, seed 1, eo-firm.");
        return 0;
    }
    const auto p = parse("simulate", args,
                         {{"out", true},
                          {"duration", true},
                          {"fp-rate", true},
                          {"imu-rate", true},
                          {"height-cm", true},
                          {"mass-kg", true},
                          {"seed", true},
                          {"condition", true},
                          {"no-imu", false},
                          {"load-cells", false}});
    if (!p.positional.empty())
        throw UsageError("simulate: unexpected argument '" + p.positional.front() + "'");
    const auto out = p.get("out");
    if (!out) throw UsageError("simulate: --out T.h5 is required");
    const SimulationParams s = simulationFrom(p);
    const Recording rec = simulate(s);
    TrialInfo info;
    info.uuid = newUuid().toStdString();
    info.protocol = "quiet-stance";
    info.condition = s.condition;
    info.device = "sim";
    writeTrialFile(*out, rec, info, nullptr);
    std::printf("%s\n", out->c_str());
    return 0;
}

int cmdConvert(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::printf(
            "Usage: swaylab-cli convert IN OUT [--imu IMU_IN [--imu-offset S]] [--height-cm H] [--mass-kg "
            "M]\n"
            "                           [--imu-height-cm H] [input options] [conventions]\n"
            "OUT ending in .h5: a trial file with results; .csv: raw channels, COP, each COM estimate and "
            "the\n"
            "IMU angle and COM, one header row of name[unit] in SI. Written atomically.\n\n%s\n%s\n%s",
            kReaderHelp, kImuFileHelp, kConventionHelp);
        return 0;
    }
    const auto p = parse("convert", args,
                         join(readerOptions(), subjectOptions(), conventionOptions(), imuFileOptions()));
    if (p.positional.size() != 2) throw UsageError("convert: expected IN OUT");
    checkImuFileOptions(p, "convert", 1);
    const std::string in = p.positional[0], out = p.positional[1];
    const ReadOptions ro = readOptionsFrom(p);
    Recording rec = readRecording(in, ro);
    attachImuFrom(p, rec, in, ro);
    const TrialResult r = analyze(rec, analysisOptionsFrom(p));
    const QString suffix = QFileInfo(QString::fromStdString(out)).suffix().toLower();
    if (suffix == "h5" || suffix == "hdf5") {
        TrialInfo info;
        info.uuid = newUuid().toStdString();
        info.condition = rec.condition;
        info.device = "import:" + QFileInfo(QString::fromStdString(in)).fileName().toStdString();
        writeTrialFile(out, rec, info, &r);
    } else if (suffix == "csv") {
        writeFileAtomically(out, trialCsv(rec, r));
    } else {
        throw UsageError("convert: OUT must end in .h5 or .csv");
    }
    std::printf("%s\n", out.c_str());
    return 0;
}

namespace {
QJsonObject patientJson(const Patient& pt) {
    QJsonObject o;
    o["id"] = pt.id;
    o["mrn"] = pt.mrn;
    o["name"] = pt.name;
    o["birth_date"] = pt.birth_date;
    o["sex"] = pt.sex;
    o["height_cm"] = pt.height_cm;
    o["mass_kg"] = pt.mass_kg;
    o["last_visit"] = pt.last_visit;
    return o;
}
}  // namespace

int cmdPatients(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts(
            "Usage: swaylab-cli patients --study DIR add --name NAME --height-cm H --mass-kg M\n"
            "                            [--birth-date YYYY-MM-DD] [--sex F|M|X] [--mrn ID]\n"
            "       swaylab-cli patients --study DIR list [--json]");
        return 0;
    }
    const auto p = parse("patients", args,
                         {{"study", true},
                          {"name", true},
                          {"height-cm", true},
                          {"mass-kg", true},
                          {"birth-date", true},
                          {"sex", true},
                          {"mrn", true},
                          {"json", false}});
    const auto dir = p.get("study");
    if (!dir) throw UsageError("patients: --study DIR is required");
    if (p.positional.empty()) throw UsageError("patients: expected add or list");
    const auto opened = openStudy(QString::fromStdString(*dir));
    Study& study = *opened;
    const std::string verb = p.positional[0];
    if (verb == "add") {
        Patient pt;
        pt.name = QString::fromStdString(p.get("name").value_or(""));
        if (pt.name.isEmpty()) throw UsageError("patients add: --name is required");
        const auto h = p.number("height-cm"), m = p.number("mass-kg");
        if (!h || !m) throw UsageError("patients add: --height-cm and --mass-kg are required");
        pt.height_cm = *h;
        pt.mass_kg = *m;
        pt.birth_date = QString::fromStdString(p.get("birth-date").value_or(""));
        pt.sex = QString::fromStdString(p.get("sex").value_or(""));
        pt.mrn = QString::fromStdString(p.get("mrn").value_or(""));
        if (!pt.sex.isEmpty() && pt.sex != "F" && pt.sex != "M" && pt.sex != "X")
            throw UsageError("patients add: --sex expects F, M or X");
        std::printf("%lld\n", static_cast<long long>(study.addPatient(pt)));
        return 0;
    }
    if (verb == "list") {
        const auto list = study.listPatients();
        if (p.has("json")) {
            QJsonArray a;
            for (const auto& pt : list) a.append(patientJson(pt));
            std::fputs(QJsonDocument(a).toJson().constData(), stdout);
        } else {
            for (const auto& pt : list)
                std::printf("%lld\t%s\t%s\t%.1f cm\t%.1f kg\n", static_cast<long long>(pt.id),
                            printable(pt.mrn).c_str(), printable(pt.name).c_str(), pt.height_cm, pt.mass_kg);
        }
        return 0;
    }
    auto idArg = [&]() -> qint64 {
        if (p.positional.size() < 2) throw UsageError("patients " + verb + ": expected a patient MRN or ID");
        return findPatient(study, "patients " + verb, p.positional[1]).id;
    };
    if (verb == "show" || verb == "edit") {
        const qint64 id = idArg();
        auto pt = study.patient(id);
        if (verb == "edit") {
            if (auto v = p.get("name")) pt->name = QString::fromStdString(*v);
            if (auto v = p.number("height-cm")) pt->height_cm = *v;
            if (auto v = p.number("mass-kg")) pt->mass_kg = *v;
            if (auto v = p.get("birth-date")) pt->birth_date = QString::fromStdString(*v);
            if (auto v = p.get("sex")) pt->sex = QString::fromStdString(*v);
            if (auto v = p.get("mrn")) pt->mrn = QString::fromStdString(*v);
            study.editPatient(id, *pt);
            pt = study.patient(id);
        }
        if (p.has("json") || verb == "show") {
            QJsonObject o = patientJson(*pt);
            QJsonArray trials;
            for (const auto& t : study.listTrials(id)) trials.append(t.uuid);
            o["trials"] = trials;
            std::fputs(QJsonDocument(o).toJson().constData(), stdout);
        }
        return 0;
    }
    if (verb == "delete") {
        study.deletePatient(idArg());
        return 0;
    }
    if (verb == "restore") {
        study.restorePatient(idArg());
        return 0;
    }
    throw UsageError("patients: unknown action '" + verb +
                     "' (expected add, list, show, edit, delete or restore)");
}

int cmdImport(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::printf(
            "Usage: swaylab-cli import --study DIR --patient ID [--condition C] FILE... [input options]\n"
            "       swaylab-cli import --study DIR --patient ID [--condition C] FILE --imu IMU_IN "
            "[--imu-offset S]\n"
            "Each file becomes an analysed trial of the patient (height and mass from the "
            "registry).\n\n%s\n%s",
            kReaderHelp, kImuFileHelp);
        return 0;
    }
    const auto p =
        parse("import", args,
              join(readerOptions(), imuFileOptions(),
                   std::vector<OptionSpec>{{"study", true}, {"patient", true}, {"condition", true}}));
    const auto dir = p.get("study");
    const auto pid = p.get("patient");
    if (!dir || !pid) throw UsageError("import: --study DIR and --patient MRN|ID are required");
    if (p.positional.empty()) throw UsageError("import: give at least one file");
    checkImuFileOptions(p, "import", p.positional.size());
    const auto opened = openStudy(QString::fromStdString(*dir));
    Study& study = *opened;
    const std::optional<Patient> pt = findPatient(study, "import", *pid);
    const ReadOptions ro = readOptionsFrom(p);
    // Read and analyse everything first: a bad file stops the import before anything is stored.
    std::vector<std::pair<Recording, TrialResult>> done;
    for (const auto& f : p.positional) {
        Recording rec = readRecording(f, ro);
        attachImuFrom(p, rec, f, ro);
        rec.subject.height_m = pt->height_cm / 100.0;
        rec.subject.mass_kg = pt->mass_kg;
        if (auto c = p.get("condition")) rec.condition = *c;
        TrialResult r = analyze(rec, AnalysisOptions{});
        done.emplace_back(std::move(rec), std::move(r));
    }
    for (std::size_t i = 0; i < done.size(); ++i) {
        TrialInfo info;
        info.patient_id = std::to_string(pt->id);
        info.protocol = "import";
        info.condition = done[i].first.condition;
        info.device = "import:" + QFileInfo(QString::fromStdString(p.positional[i])).fileName().toStdString();
        study.numberAsNextRepetition(info);
        const QString uuid = study.storeTrial(done[i].first, info, &done[i].second);
        std::printf("%s\n", uuid.toUtf8().constData());
        std::fflush(stdout);  // each stored trial said as it is committed, also through a pipe
    }
    return 0;
}

int cmdTrials(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts("Usage: swaylab-cli trials --study DIR [--patient ID] [--json]");
        return 0;
    }
    const auto p = parse("trials", args, {{"study", true}, {"patient", true}, {"json", false}});
    const auto dir = p.get("study");
    if (!dir) throw UsageError("trials: --study DIR is required");
    const auto opened = openStudy(QString::fromStdString(*dir));
    Study& study = *opened;
    std::optional<qint64> pid;
    if (auto v = p.get("patient")) pid = findPatient(study, "trials", *v).id;
    const auto rows = study.listTrials(pid);
    if (p.has("json")) {
        QJsonArray a;
        for (const auto& t : rows) {
            QJsonObject o;
            o["uuid"] = t.uuid;
            o["patient"] = t.patient_id;
            o["protocol"] = t.protocol;
            o["condition"] = t.condition;
            o["repetition"] = t.repetition;
            o["status"] = t.status;
            o["duration"] = t.duration_s;
            o["samples"] = t.samples;
            o["recorded_utc"] = t.recorded_utc;
            a.append(o);
        }
        std::fputs(QJsonDocument(a).toJson().constData(), stdout);
    } else {
        for (const auto& t : rows)
            std::printf("%s\t%lld\t%s\t%s\t%s\t%.1f s\t%lld\n", t.uuid.toUtf8().constData(),
                        static_cast<long long>(t.patient_id), printable(t.protocol).c_str(),
                        printable(t.condition).c_str(), printable(t.status).c_str(), t.duration_s,
                        static_cast<long long>(t.samples));
    }
    return 0;
}

int cmdBatch(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::printf(
            "Usage: swaylab-cli batch --study DIR [--reanalyze] [--rebuild-index] [--export OUT "
            "[--anonymise]\n"
            "                          [--no-csv]] [conventions]\n"
            "--rebuild-index  rebuild the registry's trial rows from the trial files alone\n"
            "--reanalyze      re-analyse every trial with the given conventions (progress on stderr)\n"
            "--export OUT     OUT/results.json (every measure of every trial), OUT/summary.csv (one row per\n"
            "                 trial) and OUT/trials/<uuid>.csv (raw channels, COP, each COM, IMU angle)\n"
            "--anonymise      research export: pseudonymous patient ids, age in years, days since the first\n"
            "                 visit; no names, MRNs, birth dates or dates\n"
            "--no-csv         leave out the per-trial CSV files\n"
            "--keep-free-text with --anonymise: keep conditions that are free text (else \"other\")\n\n%s",
            kConventionHelp);
        return 0;
    }
    const auto p = parse("batch", args,
                         join(conventionOptions(), std::vector<OptionSpec>{{"study", true},
                                                                           {"reanalyze", false},
                                                                           {"rebuild-index", false},
                                                                           {"export", true},
                                                                           {"anonymise", false},
                                                                           {"anonymize", false},
                                                                           {"no-csv", false},
                                                                           {"keep-free-text", false}}));
    const auto dir = p.get("study");
    if (!dir) throw UsageError("batch: --study DIR is required");
    if (!p.has("reanalyze") && !p.has("rebuild-index") && !p.get("export"))
        throw UsageError("batch: give --reanalyze, --rebuild-index and/or --export OUT");
    // --rebuild-index works on a damaged registry too: it is set aside (and said where), then the
    // registry is rebuilt from the trial files.
    const QString studyDir = QString::fromStdString(*dir);
    if (p.has("rebuild-index")) {
        bool damaged = !Study::registryProblem(studyDir).isEmpty();
        if (!damaged) try {
                Study probe(studyDir);
            } catch (const DamagedRegistryError&) {
                damaged = true;
            }
        if (damaged)
            std::printf("the damaged registry was set aside as %s\n",
                        Study::setRegistryAside(studyDir).toLocal8Bit().constData());
    }
    const auto opened = openStudy(studyDir);
    Study& study = *opened;
    std::vector<std::string> errors;
    if (p.has("rebuild-index")) {
        const auto n = study.rebuildIndex(&errors);
        std::printf("rebuilt %zu trial row(s)\n", n);
    }
    // Progress on stderr for the long passes; Ctrl-C stops between trials.
    const auto progress = [](std::size_t done, std::size_t total) {
        if (total > 0 && (done % 10 == 0 || done == total)) std::fprintf(stderr, "\r%zu/%zu", done, total);
        return !stopRequested();
    };
    if (p.has("reanalyze")) {
        QElapsedTimer t;
        t.start();
        const auto n = study.reanalyze(analysisOptionsFrom(p), progress, &errors);
        std::fprintf(stderr, "\n");
        std::printf("re-analysed %zu trial(s) in %.2f s\n", n, static_cast<double>(t.elapsed()) / 1000.0);
    }
    if (const auto out = p.get("export")) {
        ExportOptions eo;
        eo.anonymise = p.has("anonymise") || p.has("anonymize");
        eo.csv = !p.has("no-csv");
        eo.freeTextConditions = p.has("keep-free-text");
        QElapsedTimer t;
        t.start();
        const auto r = exportStudy(study, QString::fromStdString(*out), eo, progress);
        std::fprintf(stderr, "\n");
        errors.insert(errors.end(), r.errors.begin(), r.errors.end());
        std::printf("exported %zu trial(s) to %s in %.2f s%s\n", r.trials, out->c_str(),
                    static_cast<double>(t.elapsed()) / 1000.0, eo.anonymise ? " (anonymised)" : "");
        if (r.deletedPatientTrials)
            std::printf("left out %zu trial(s) of deleted patients\n", r.deletedPatientTrials);
    }
    for (const auto& e : errors) std::fprintf(stderr, "swaylab-cli: %s\n", printable(e).c_str());
    return errors.empty() ? 0 : 1;
}

int cmdRecord(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts(
            "Usage: swaylab-cli record --study DIR --patient ID --protocol NAME [--condition C]\n"
            "                          [--device sim|serial:PATH|wbb:PATH|replay:FILE] [--duration S] "
            "[--seed N]\n"
            "Records one trial headless: S seconds (--duration, default 30) on the device's clock, whatever\n"
            "the device. Samples go to an append-only journal (flushed 4× per second) and, when the trial\n"
            "ends, into an analysed trial file. SIGINT/SIGTERM stop early and store the trial as 'aborted';\n"
            "a device that fails (silent, disconnected, a changed header) ends it as 'incomplete' with the\n"
            "reason, exit 1; after a crash the next command on the study recovers the journal.\n"
            "Prints 'recording UUID' when acquisition starts and the trial's UUID when it is stored.");
        return 0;
    }
    const auto p = parse("record", args,
                         {{"study", true},
                          {"patient", true},
                          {"protocol", true},
                          {"condition", true},
                          {"device", true},
                          {"duration", true},
                          {"seed", true}});
    const auto dir = p.get("study");
    const auto pid = p.get("patient");
    const auto protocol = p.get("protocol");
    if (!dir || !pid || !protocol)
        throw UsageError("record: --study DIR, --patient MRN|ID and --protocol NAME are required");
    const double duration = p.number("duration").value_or(30.0);
    if (!(duration > 0 && duration <= 3600)) throw UsageError("record: --duration must be in (0, 3600] s");
    const auto opened = openStudy(QString::fromStdString(*dir));
    Study& study = *opened;
    const std::optional<Patient> pt = findPatient(study, "record", *pid);
    const std::string dev = p.get("device").value_or("sim");
    // The protocol and the condition as the protocol file defines them (a typo was recorded as is).
    const auto protocols = loadProtocols();
    const auto proto = std::find_if(protocols.begin(), protocols.end(),
                                    [&](const Protocol& x) { return x.id.toStdString() == *protocol; });
    if (proto == protocols.end()) {
        QStringList known;
        for (const auto& x : protocols) known << x.id;
        throw UsageError("record: no protocol '" + *protocol + "' (known: " + known.join(", ").toStdString() +
                         ")");
    }
    const std::string condition = p.get("condition").value_or(proto->conditions.front().id.toStdString());
    if (std::none_of(proto->conditions.begin(), proto->conditions.end(),
                     [&](const ProtocolCondition& c) { return c.id.toStdString() == condition; })) {
        QStringList known;
        for (const auto& c : proto->conditions) known << c.id;
        throw UsageError("record: protocol " + *protocol + " has no condition '" + condition +
                         "' (its conditions: " + known.join(", ").toStdString() + ")");
    }
    DeviceContext ctx;
    ctx.duration_s = duration;
    ctx.height_m = pt->height_cm / 100.0;
    ctx.mass_kg = pt->mass_kg;
    ctx.condition = condition;
    ctx.seed = static_cast<std::uint64_t>(p.number("seed").value_or(1));
    if (!deviceKindOf(dev)) throw UsageError("record: --device expects " + deviceSpecForms());
    std::unique_ptr<Device> device;
    try {
        device = makeDevice(dev, ctx);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("record: ") + e.what());
    }
    TrialInfo info;
    info.uuid = newUuid().toStdString();
    info.patient_id = std::to_string(pt->id);
    info.protocol = *protocol;
    info.condition = condition;
    info.device = dev;
    info.recorded_utc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    const QString uuid = QString::fromStdString(info.uuid);
    DeviceRunner runner(std::move(device), 4096);
    std::unique_ptr<JournalWriter> journal;
    Recording rec;
    QString failure;
    bool finished = false;
    QEventLoop loop;
    QObject context;
    QObject::connect(runner.device(), &Device::stateChanged, &context, [&](DeviceState s, const QString& m) {
        if (s == DeviceState::Error) failure = m;
        if (s == DeviceState::Finished || s == DeviceState::Error) finished = true;
    });
    QObject::connect(runner.device(), &Device::problem, &context, [](const QString& m) {
        std::fprintf(stderr, "swaylab-cli: %s\n", printable(m).c_str());
    });
    stopRequested();  // installs the handlers before acquisition starts
    QElapsedTimer clock;
    QTimer drain;
    drain.setInterval(50);
    QObject::connect(&drain, &QTimer::timeout, &context, [&] {
        for (auto& b : runner.buffer()->pullAll()) {
            if (!journal) {
                Recording layout = b.data;
                layout.subject.height_m = pt->height_cm / 100.0;
                layout.subject.mass_kg = pt->mass_kg;
                journal =
                    std::make_unique<JournalWriter>(study.journalPath(uuid).toStdString(), layout, info);
                std::printf("recording %s\n", info.uuid.c_str());
                std::fflush(stdout);
                clock.start();
            }
            journal->append(b);
            appendBlock(rec, b.data);
        }
        // The trial's length is the device's: its time stamps, not the wall clock.
        const auto until = recordedUntil(rec);
        const double origin = recordedFrom(rec);
        const bool done = until && *until - origin >= duration - 1e-9;
        // A device that stops delivering without saying so: the wall clock as the last resort.
        if (!done && !finished && clock.isValid() &&
            clock.elapsed() > static_cast<qint64>(duration * 1000) + 5000)
            failure = QStringLiteral("the device delivered %1 s of the %2 s in %3 s")
                          .arg(until ? *until - origin : 0.0, 0, 'f', 2)
                          .arg(duration)
                          .arg(static_cast<double>(clock.elapsed()) / 1000.0, 0, 'f', 1);
        if (done || finished || stopRequested() || !failure.isEmpty()) loop.quit();
    });
    runner.prepare();
    runner.start();
    drain.start();
    loop.exec();
    runner.stop();
    runner.shutdown();
    for (auto& b : runner.buffer()->pullAll()) {
        if (journal) journal->append(b);
        appendBlock(rec, b.data);
    }
    if (journal) journal->flush();
    if (rec.recordedSamples() == 0) {
        if (journal) std::remove(journal->path().c_str());
        throw std::runtime_error("record: no samples received" +
                                 (failure.isEmpty() ? std::string() : ": " + failure.toStdString()));
    }
    // What the device does not declare itself, from the study's device settings.
    const auto settings = study.deviceSettings();
    if (const auto s = settings.find(deviceKindOf(dev)->id); s != settings.end())
        applyDeviceSettings(rec, s->second);
    // Exactly --duration of the device's time (a device sends on to the stop command).
    truncateRecording(rec, recordedFrom(rec) + duration);
    rec.subject.height_m = pt->height_cm / 100.0;
    rec.subject.mass_kg = pt->mass_kg;
    rec.condition = condition;
    rec.metadata["acquisition.dropped_samples"] = std::to_string(runner.buffer()->droppedSamples());
    rec.metadata["acquisition.dropped_blocks"] = std::to_string(runner.buffer()->droppedBlocks());
    rec.metadata["acquisition.requested_s"] = std::to_string(duration);
    info.status = stopRequested() ? "aborted" : failure.isEmpty() ? "complete" : "incomplete";
    if (!failure.isEmpty()) {
        info.notes = "ended early: " + failure.toStdString();
        rec.metadata[link_key::kEndedEarly] = failure.toStdString();
    }
    const TrialResult r = analyze(rec, AnalysisOptions{});
    try {
        study.storeTrial(rec, info, &r);
    } catch (const StorageError& e) {
        // The file is written, the registry (a server that went down) is not: the journal stays,
        // and this workstation registers the trial when it next opens the study.
        const QString file = study.trialPath(QString::fromStdString(info.uuid));
        if (!QFileInfo::exists(file)) throw;
        journal.reset();
        throw std::runtime_error("record: trial " + info.uuid + " is kept in " + printable(file) +
                                 " and its journal, but not registered (" + printable(e.what()) +
                                 "); it is registered when this workstation next opens the study");
    }
    const std::string jp = journal ? journal->path() : std::string();
    journal.reset();
    if (!jp.empty()) std::remove(jp.c_str());  // stored: the journal has done its job
    std::printf("%s\n", info.uuid.c_str());
    if (!failure.isEmpty())
        std::fprintf(stderr, "swaylab-cli: %s (the samples before it were stored)\n",
                     printable(failure).c_str());
    return failure.isEmpty() ? 0 : 1;
}

int cmdDevices(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts(
            "Usage: swaylab-cli devices --study DIR list [--json]\n"
            "       swaylab-cli devices --study DIR set KIND [--cells APxML] [--imu-height M]\n"
            "       swaylab-cli devices --study DIR clear KIND\n"
            "What a device does not declare itself, per kind of device (sim, serial, wbb, replay), kept in\n"
            "the study (devices.json) for record and the GUI: the load cells' distances [m] front-back x\n"
            "left-right, and the IMU's height above the ankle [m]. A version-2 serial device's own header\n"
            "wins; each trial records where its values came from.");
        return 0;
    }
    const auto p =
        parse("devices", args, {{"study", true}, {"cells", true}, {"imu-height", true}, {"json", false}});
    const auto dir = p.get("study");
    if (!dir) throw UsageError("devices: --study DIR is required");
    if (p.positional.empty()) throw UsageError("devices: expected list, set KIND or clear KIND");
    const auto opened = openStudy(QString::fromStdString(*dir));
    Study& study = *opened;
    const std::string verb = p.positional[0];
    if (verb == "list") {
        const auto all = study.deviceSettings();
        if (p.has("json")) {
            QJsonObject o;
            for (const auto& [k, s] : all) o[QString::fromStdString(k)] = toJson(s);
            std::fputs(QJsonDocument(o).toJson().constData(), stdout);
        } else {
            for (const auto& [k, s] : all)
                std::printf(
                    "%s	cells %s	imu height %s\n", k.c_str(),
                    s.cells_ap_m
                        ? (std::to_string(*s.cells_ap_m) + " x " + std::to_string(*s.cells_ml_m)).c_str()
                        : "-",
                    s.imu_height_m ? (std::to_string(*s.imu_height_m) + " m").c_str() : "-");
        }
        return 0;
    }
    if ((verb != "set" && verb != "clear") || p.positional.size() != 2)
        throw UsageError("devices: expected list, set KIND or clear KIND");
    const std::string kind = p.positional[1];
    if (!deviceKindOf(kind) || kind.find(':') != std::string::npos)
        throw UsageError("devices " + verb + ": '" + kind + "' is no kind of device (" + deviceSpecForms() +
                         ")");
    DeviceSettings s;
    if (verb == "set") {
        auto all = study.deviceSettings();
        if (all.count(kind)) s = all[kind];
        if (const auto c = p.get("cells")) {
            const auto x = c->find('x');
            char* e1 = nullptr;
            char* e2 = nullptr;
            const double ap = x == std::string::npos ? NAN : std::strtod(c->c_str(), &e1);
            const double ml = x == std::string::npos ? NAN : std::strtod(c->c_str() + x + 1, &e2);
            if (!(ap > 0 && ap <= 2 && ml > 0 && ml <= 2) || e1 != c->c_str() + x || *e2 != 0)
                throw UsageError("devices set: --cells expects APxML in metres, e.g. 0.40x0.40");
            s.cells_ap_m = ap;
            s.cells_ml_m = ml;
        }
        if (const auto h = p.number("imu-height")) {
            if (!(*h > 0.1 && *h <= 2.5))
                throw UsageError("devices set: --imu-height expects metres in (0.1, 2.5]");
            s.imu_height_m = *h;
        }
        if (!p.get("cells") && !p.get("imu-height"))
            throw UsageError("devices set: give --cells APxML and/or --imu-height M");
    }
    study.setDeviceSettings(kind, s);
    return 0;
}

int cmdDemo(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::puts(
            "Usage: swaylab-cli demo [--out DIR] [--seed N]\n"
            "Headless end to end: a simulated subject (170 cm, 70 kg) stands 30 s eyes open and 30 s eyes\n"
            "closed on a simulated plate with a trunk IMU; both trials are analysed and stored in the study\n"
            "DIR (default ./demo-study); the results also go to DIR/exports/demo-results.json.");
        return 0;
    }
    const auto p = parse("demo", args, {{"out", true}, {"seed", true}});
    const QString dir = QString::fromStdString(p.get("out").value_or("demo-study"));
    const auto opened = openStudy(dir);
    Study& study = *opened;
    Patient pt;
    pt.name = "Demo Subject";
    pt.mrn = "DEMO-001";
    pt.height_cm = 170;
    pt.mass_kg = 70;
    pt.sex = "X";
    const qint64 pid = study.addPatient(pt);
    QJsonArray trials;
    MeasureSet eo, ec;
    for (const char* cond : {"eo-firm", "ec-firm"}) {
        SimulationParams s;
        s.duration_s = 30;
        s.condition = cond;
        s.seed = static_cast<std::uint64_t>(p.number("seed").value_or(1)) + (cond[1] == 'c' ? 1 : 0);
        const Recording rec = simulate(s);
        const TrialResult r = analyze(rec, AnalysisOptions{});
        TrialInfo info;
        info.patient_id = std::to_string(pid);
        info.protocol = "romberg";
        info.condition = cond;
        info.device = "sim";
        const QString uuid = study.storeTrial(rec, info, &r);
        trials.append(trialResultJson(study.trialPath(uuid), fileSha256(study.trialPath(uuid)), r));
        (cond[1] == 'o' ? eo : ec) = r.measures;
        std::printf("%s: area %.2f cm², velocity %.2f cm/s, mean power frequency %.3f Hz -> %s\n", cond,
                    r.measures.value("cop.ellipse_area_95").value_or(NAN) * 1e4,
                    r.measures.value("cop.mean_velocity").value_or(NAN) * 100,
                    r.measures.value("cop.mean_power_frequency").value_or(NAN),
                    study.trialPath(uuid).toUtf8().constData());
    }
    const auto rq = rombergQuotient(eo, ec, "cop.ellipse_area_95");
    std::printf("Romberg quotient (ellipse area, EC/EO): %.2f\n", rq.value_or(NAN));
    QDir().mkpath(dir + "/exports");
    QJsonObject doc;
    doc["trials"] = trials;
    const QString json = dir + "/exports/demo-results.json";
    writeFileAtomically(json.toStdString(), QJsonDocument(doc).toJson().toStdString());
    std::printf("Study: %s\nResults: %s\n", QDir(dir).absolutePath().toUtf8().constData(),
                QFileInfo(json).absoluteFilePath().toUtf8().constData());
    return 0;
}

}  // namespace swaylab::cli
