// swaylab-report: the PDF report of one visit, run by `swaylab-cli report` (kept apart so that the
// analysis commands of swaylab-cli load no GUI library). Wiring only.
#include <QDir>
#include <QGuiApplication>
#include <cstdio>

#include "swaylab/core/version.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/report.h"

namespace {
const char* kUsage =
    "Usage: swaylab-cli report --study DIR --patient ID [--visit YYYY-MM-DD] [--out FILE.pdf]\n"
    "                          [--anonymise] [--norms bds2016|pds2017] [--clinic TEXT]\n"
    "                          [--examiner NAME] [--units cm|mm]\n"
    "Writes the A4 PDF report of the patient's visit (default: the latest): per condition the\n"
    "stabilogram with the 95 % ellipse, the COP/COM time series and the measures against the\n"
    "norms (median of the repetitions), the Romberg quotients and ratios, and the quality flags.\n"
    "--anonymise replaces the name, MRN and birth date by a pseudonym and the age.\n"
    "Default output: DIR/exports/report-<patient>-<visit>.pdf. Prints the path and the page count.\n";
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    QStringList a = app.arguments().mid(1);
    if (!a.isEmpty() && a.front() == QLatin1String("report")) a.pop_front();
    QString study, patient, visit, out;
    swaylab::ReportOptions opt;
    for (int i = 0; i < a.size(); ++i) {
        const QString k = a[i];
        auto val = [&]() -> QString {
            if (i + 1 >= a.size()) {
                std::fprintf(stderr, "swaylab-cli report: %s needs a value\n", qPrintable(k));
                std::exit(2);
            }
            return a[++i];
        };
        if (k == "--help" || k == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (k == "--study")
            study = val();
        else if (k == "--patient")
            patient = val();
        else if (k == "--visit")
            visit = val();
        else if (k == "--out")
            out = val();
        else if (k == "--anonymise" || k == "--anonymize")
            opt.anonymised = true;
        else if (k == "--norms")
            opt.normsId = val();
        else if (k == "--clinic")
            opt.clinic = val();
        else if (k == "--examiner")
            opt.examiner = val();
        else if (k == "--units") {
            const QString u = val();
            if (u != "cm" && u != "mm") {
                std::fprintf(stderr, "swaylab-cli report: --units must be cm or mm, not %s\n", qPrintable(u));
                return 2;
            }
            opt.cm = u == "cm";
        } else {
            std::fprintf(stderr, "swaylab-cli report: unknown option %s\n%s", qPrintable(k), kUsage);
            return 2;
        }
    }
    if (study.isEmpty() || patient.isEmpty()) {
        std::fprintf(stderr, "swaylab-cli report: --study DIR and --patient ID are required\n");
        return 2;
    }
    try {
        swaylab::Study s(study);
        bool ok = false;
        qint64 id = patient.toLongLong(&ok);
        if (!ok)
            for (const auto& p : s.listPatients())
                if (p.mrn == patient) id = p.id, ok = true;
        if (!ok) throw std::runtime_error("report: no patient with id or MRN " + patient.toStdString());
        const auto data = swaylab::buildReport(s, id, visit, opt);
        if (out.isEmpty()) {
            QDir(study).mkpath("exports");
            out = QDir(study).filePath(
                QStringLiteral("exports/report-%1-%2%3.pdf")
                    .arg(id)
                    .arg(data.visitDate, opt.anonymised ? QStringLiteral("-anon") : QString()));
        }
        const int pages = swaylab::writeReportPdf(data, opt, out);
        std::printf("%s\t%d page(s)\n", qPrintable(out), pages);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swaylab-cli: %s\n", e.what());
        return 1;
    }
}
