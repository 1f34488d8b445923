#include "swaylab/ui/study_jobs.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>

#include "swaylab/core/analysis.h"
#include "swaylab/devices/reader.h"
#include "swaylab/storage/study.h"
#include "swaylab/storage/work_pool.h"

namespace swaylab {

int importRecordings(Study& study, const ImportRequest& request, QWidget* parent, QStringList& problems) {
    const auto pt = study.patient(request.patientId);
    if (!pt) return 0;
    const QStringList& files = request.files;
    QProgressDialog progress(
        QObject::tr("Importing %n recording(s)…", nullptr, static_cast<int>(files.size())),
        QObject::tr("Cancel"), 0, static_cast<int>(files.size()), parent);
    progress.setObjectName("importProgress");
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    int stored = 0;
    for (int i = 0; i < files.size(); ++i) {
        if (progress.wasCanceled()) {
            problems << QObject::tr("Import cancelled: %n file(s) not imported.", nullptr,
                                    static_cast<int>(files.size() - i));
            break;
        }
        progress.setValue(i);
        progress.setLabelText(QObject::tr("Reading %1…").arg(QFileInfo(files[i]).fileName()));
        const std::string path = files[i].toStdString();
        const double h = pt->height_cm / 100.0, m = pt->mass_kg;
        const Conventions conv = request.conventions;
        const std::string condition =
            i < request.conditions.size() ? request.conditions[i].toStdString() : std::string();
        // Reading and analysis in a worker; the event loop keeps the window alive.
        QFutureWatcher<std::pair<Recording, TrialResult>> w;
        QEventLoop loop;
        QObject::connect(&w, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
        const bool given = i < request.conditions.size();
        w.setFuture(QtConcurrent::run(workPool(), [path, h, m, conv, condition, given] {
            Recording rec = readRecording(path);
            rec.subject.height_m = h;
            rec.subject.mass_kg = m;
            if (given) rec.condition = condition;
            AnalysisOptions ao;
            ao.conventions = conv;
            TrialResult r = analyze(rec, ao);
            return std::make_pair(std::move(rec), std::move(r));
        }));
        loop.exec();
        try {
            auto [rec, result] = w.result();
            TrialInfo info;
            info.patient_id = std::to_string(pt->id);
            info.protocol = "import";
            info.condition = rec.condition;
            info.device = "import:" + QFileInfo(files[i]).fileName().toStdString();
            study.numberAsNextRepetition(info);
            study.storeTrial(rec, info, &result);
            ++stored;
        } catch (const std::exception& e) {
            problems << QStringLiteral("%1: %2").arg(QFileInfo(files[i]).fileName(),
                                                     QString::fromStdString(e.what()));
        }
    }
    progress.setValue(static_cast<int>(files.size()));
    return stored;
}

int reanalyseStudy(const QString& dir, const Conventions& conventions, QWidget* parent, QStringList& problems,
                   bool& cancelled) {
    QProgressDialog progress(QObject::tr("Re-analysing the study…"), QObject::tr("Cancel"), 0, 0, parent);
    progress.setObjectName("reanalyzeProgress");
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    std::atomic<std::size_t> done{0}, total{0};
    std::atomic<bool> cancel{false};
    std::size_t n = 0;
    std::vector<std::string> errors;
    // The coordinating thread owns its registry connection and waits for the pool's workers: a
    // thread of its own, not one of the pool's.
    QThread* worker = QThread::create([&] {
        try {
            Study s(dir);
            AnalysisOptions ao;
            ao.conventions = conventions;
            n = s.reanalyze(
                ao,
                [&](std::size_t d, std::size_t t) {
                    done = d;
                    total = t;
                    return !cancel.load();
                },
                &errors);
        } catch (const std::exception& e) {
            errors.push_back(e.what());
        }
    });
    QEventLoop loop;
    QObject::connect(worker, &QThread::finished, &loop, &QEventLoop::quit);
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, &progress, [&] {
        if (total > 0) {
            progress.setMaximum(static_cast<int>(total.load()));
            progress.setValue(static_cast<int>(done.load()));
            progress.setLabelText(
                QObject::tr("Re-analysing trial %1 of %2…").arg(done.load()).arg(total.load()));
        }
    });
    // The Cancel button (or Esc) emits canceled(): taken at once. Polling wasCanceled() on the tick
    // missed it: the tick's setValue() on the re-shown dialog cleared the flag first, and the
    // re-analysis ran to the end.
    QObject::connect(&progress, &QProgressDialog::canceled, &progress, [&] { cancel = true; });
    tick.start(100);
    worker->start();
    loop.exec();
    worker->wait();
    delete worker;
    tick.stop();
    progress.setValue(progress.maximum());
    for (const auto& e : errors) problems << QString::fromStdString(e);
    cancelled = cancel.load();
    return static_cast<int>(n);
}

}  // namespace swaylab
