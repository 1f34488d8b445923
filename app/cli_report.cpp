// `swaylab-cli report`: the A4 PDF report of one visit (ui/report). Runs under the QGuiApplication
// that cli_main.cpp creates for this command.
#include <QDir>
#include <cstdio>

#include "cli_analyze.h"
#include "cli_args.h"
#include "cli_commands.h"
#include "cli_common.h"
#include "swaylab/storage/exports.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/report.h"

namespace swaylab::cli {

int cmdReport(const std::vector<std::string>& args) {
    if (wantsHelp(args)) {
        std::fputs(
            "Usage: swaylab-cli report --study DIR --patient MRN|ID [--visit YYYY-MM-DD] [--out FILE.pdf]\n"
            "                          [--anonymise] [--norms bds2016|pds2017] [--clinic TEXT]\n"
            "                          [--examiner NAME] [--units cm|mm]\n"
            "Writes the A4 PDF report of the patient's visit (default: the latest): per condition the\n"
            "stabilogram with the 95 % ellipse, the COP/COM time series and the measures against the\n"
            "norms (median of the repetitions), the Romberg quotients and ratios, and the quality flags.\n"
            "--anonymise replaces the name, MRN and birth date by a pseudonym and the age.\n"
            "Default output: DIR/exports/report-<patient>-<visit>.pdf (anonymised: "
            "report-<pseudonym>-day<N>.pdf).\nPrints the path and the page count. The PDF is owner-only "
            "(0600).\n",
            stdout);
        return 0;
    }
    const auto p = parse("report", args,
                         {{"study", true},
                          {"patient", true},
                          {"visit", true},
                          {"out", true},
                          {"anonymise", false},
                          {"anonymize", false},
                          {"norms", true},
                          {"clinic", true},
                          {"examiner", true},
                          {"units", true}});
    const auto dir = p.get("study");
    const auto patientArg = p.get("patient");
    if (!dir || !patientArg) throw UsageError("report: --study DIR and --patient MRN|ID are required");
    ReportOptions opt;
    opt.anonymised = p.has("anonymise") || p.has("anonymize");
    if (auto v = p.get("norms")) opt.normsId = QString::fromStdString(*v);
    if (auto v = p.get("clinic")) opt.clinic = QString::fromStdString(*v);
    if (auto v = p.get("examiner")) opt.examiner = QString::fromStdString(*v);
    if (auto u = p.get("units")) {
        if (*u != "cm" && *u != "mm") throw UsageError("report: --units must be cm or mm, not " + *u);
        opt.cm = *u == "cm";
    }
    const QString study = QString::fromStdString(*dir);
    const auto opened = openStudy(study);
    Study& s = *opened;
    const Patient pt = findPatient(s, "report", *patientArg);
    const QString visit = QString::fromStdString(p.get("visit").value_or(""));
    const auto data = buildReport(s, pt.id, visit, opt);
    QString out = QString::fromStdString(p.get("out").value_or(""));
    if (out.isEmpty()) {
        // exports/ is the study's: owner-only, as the rest of it.
        const QString exports = QDir(study).filePath(QStringLiteral("exports"));
        if (!QDir().mkpath(exports))
            throw std::runtime_error(exports.toStdString() + ": cannot create the folder");
        QFile::setPermissions(exports,
                              QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        // An anonymised report's name has neither the patient's id nor the date.
        out = QDir(exports).filePath(opt.anonymised
                                         ? QStringLiteral("report-%1-day%2.pdf")
                                               .arg(patientPseudonym(s, pt.id))
                                               .arg(data.daysSinceFirstVisit)
                                         : QStringLiteral("report-%1-%2.pdf").arg(pt.id).arg(data.visitIso));
    }
    const int pages = writeReportPdf(data, opt, out);
    std::printf("%s\t%d page(s)\n", qPrintable(out), pages);
    return 0;
}

}  // namespace swaylab::cli
