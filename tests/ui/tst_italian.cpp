// The main screens in Italian, offscreen: every visible text on the patient list and page, the
// acquisition screen (live view and protocol panel), the limits-of-stability screen, the review
// and the trends, and every menu, is checked against the English sources of the translation file:
// no text that has an Italian translation may appear in English.
#include <qcustomplot.h>
#include <QAbstractButton>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QXmlStreamReader>

#include <QtTest>

#include "swaylab/core/analysis.h"
#include "swaylab/core/quality.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/main_window.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/norms.h"
#include "swaylab/ui/patients_panel.h"
#include "swaylab/ui/protocol_panel.h"
#include "swaylab/ui/review_view.h"

using namespace swaylab;

namespace {
QString plain(QString s) {
    s.remove(QRegularExpression("<[^>]*>"));
    s.remove('&');
    return s.trimmed();
}
// English sources whose Italian text differs (those must never be on screen in Italian).
QSet<QString> translatableSources() {
    QFile f(QStringLiteral(SWAYLAB_SOURCE_DIR "/resources/translations/swaylab_it.ts"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    QXmlStreamReader x(&f);
    QSet<QString> out;
    QString src;
    while (!x.atEnd()) {
        x.readNext();
        if (x.isStartElement() && x.name() == QLatin1String("source")) src = x.readElementText();
        if (x.isStartElement() && x.name() == QLatin1String("translation")) {
            const QString t = x.readElementText(QXmlStreamReader::IncludeChildElements);
            if (!t.isEmpty() && plain(t) != plain(src) && !src.contains('%')) out.insert(plain(src));
        }
    }
    return out;
}
// A study at `dir` with one patient and `rec` analysed and stored as her eyes-open trial.
QString studyWithOneTrial(const QString& dir, const Recording& rec, const std::string& protocol) {
    Study s(dir);
    Patient p;
    p.name = "Giulia Ricci";
    p.mrn = "GR-1";
    p.birth_date = "1950-03-03";
    p.height_cm = 163;
    p.mass_kg = 60;
    TrialInfo info;
    info.patient_id = std::to_string(s.addPatient(p));
    info.protocol = protocol;
    info.condition = "eo-firm";
    const TrialResult r = analyze(rec, AnalysisOptions{});
    return s.storeTrial(rec, info, &r);
}
QStringList visibleTexts(QWidget* root) {
    QStringList t;
    for (QWidget* w : root->findChildren<QWidget*>()) {
        if (!w->isVisibleTo(root) || !w->isVisible()) continue;
        if (auto* l = qobject_cast<QLabel*>(w)) t << l->text();
        if (auto* b = qobject_cast<QAbstractButton*>(w)) t << b->text() << b->toolTip();
        if (auto* e = qobject_cast<QLineEdit*>(w)) t << e->placeholderText();
        if (auto* tw = qobject_cast<QTabWidget*>(w))
            for (int i = 0; i < tw->count(); ++i) t << tw->tabText(i);
        if (auto* d = qobject_cast<QDockWidget*>(w)) t << d->windowTitle();
        if (auto* h = qobject_cast<QHeaderView*>(w))
            if (h->model())
                for (int i = 0; i < h->count(); ++i)
                    t << h->model()->headerData(i, h->orientation()).toString();
        if (auto* tree = qobject_cast<QTreeWidget*>(w))
            for (int i = 0; i < tree->columnCount(); ++i) t << tree->headerItem()->text(i);
        t << w->accessibleName();
    }
    return t;
}
}  // namespace

class TestItalian : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        QCoreApplication::setOrganizationName("SwayLabTest");
        QCoreApplication::setApplicationName("tst_ui_italian");
        QVERIFY(installLanguage("it"));
    }
    void mainScreensHaveNoEnglishLeft() {
        const QSet<QString> english = translatableSources();
        QVERIFY2(english.size() > 300, qPrintable(QString::number(english.size())));
        QTemporaryDir dir;
        SimulationParams sp;
        sp.duration_s = 30;
        const QString uuid = studyWithOneTrial(dir.path(), simulate(sp), "romberg");
        MainWindow w(dir.path());
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.patients()->selectPatient(w.study()->listPatients().front().id);
        QStringList seen;
        auto check = [&](const char* screen) {
            for (const QString& raw : visibleTexts(&w)) {
                for (const QString& line : plain(raw).split('\n')) {
                    const QString t = line.trimmed();
                    if (t.isEmpty()) continue;
                    QVERIFY2(!english.contains(t),
                             qPrintable(QString("%1: untranslated \"%2\"").arg(screen, t)));
                    seen << t;
                }
            }
        };
        check("patients");
        QVERIFY(seen.contains("Paziente") || seen.contains("Pazienti"));
        // Menus and their actions.
        for (QAction* m : w.menuBar()->actions()) {
            QVERIFY2(!english.contains(plain(m->text())), qPrintable(m->text()));
            if (m->menu())
                for (QAction* a : m->menu()->actions())
                    if (!a->isSeparator())
                        QVERIFY2(!english.contains(plain(a->text())), qPrintable(a->text()));
        }
        QVERIFY(plain(w.menuBar()->actions().at(1)->text()) == "Modifica");
        w.tabs()->setCurrentIndex(1);
        check("acquisition");
        QVERIFY(w.protocolPanel()->phaseLabel()->text() == "Nessun protocollo in corso");
        QVERIFY(w.review()->showTrial(w.study(), uuid));
        w.tabs()->setCurrentWidget(w.review());
        check("review");
        w.tabs()->setCurrentIndex(3);
        check("trends");
        // Protocol names and instructions come from the protocol file's Italian texts.
        bool romberg = false;
        for (const auto& p : w.protocolPanel()->protocols())
            romberg |= p.name.startsWith("Romberg (occhi aperti");
        QVERIFY(romberg);
        // The limits-of-stability screen during a run.
        GuidedOptions o;
        o.countdown_s = 0;
        o.auto_tare = true;
        GuidedSession* g = w.startProtocol("limits-of-stability", o);
        QVERIFY(g);
        check("limits of stability");
        QVERIFY(w.protocolPanel()->instructions()->text().contains("pedana"));
        g->abort();
        QVERIFY(seen.size() > 60);
    }
    // Every quality message core can make comes out in Italian, its numbers with decimal commas;
    // a message made from no known text (an older file's, a reader's) is shown as it is.
    void qualityMessagesAreTranslated() {
        QCOMPARE(textTemplates().size(), std::size_t{63});
        for (const TextTemplate& t : textTemplates()) {
            const Text msg = coded(t.code, {std::string("1234"), std::string("2.5"), std::string("ip_filter"),
                                            std::string("0.125")});
            const QString it = qualityText(msg);
            QVERIFY2(it != QString::fromStdString(msg.english()), t.code);
            QVERIFY2(!it.contains(QRegularExpression("%[1-9]")), qPrintable(it));  // every argument put in
            if (std::string_view(t.english).find("%2") != std::string_view::npos)
                QVERIFY2(it.contains("2,5"), qPrintable(it));
        }
        QCOMPARE(qualityText(coded(quality_text::kLowFz, {std::string("100"), std::string("26.58")})),
                 QString("100 campione/i con forza verticale sotto 26,58 N (fuori dalla pedana o passo; COP "
                         "mascherato)"));
        QCOMPARE(qualityText(coded(quality_text::kSegment, {std::string("21"), std::string("60")})),
                 QString("analisi limitata al tratto valido più lungo, 21–60 s"));
        // A text without a code (an older file's, a reader's) is shown as it is.
        QCOMPARE(qualityText(Text(std::string("a message of another version"))),
                 QString("a message of another version"));
        // A model's refusal inside a flag's text is translated too.
        QCOMPARE(qualityText(coded(quality_text::kImuInvalid,
                                   {coded(quality_text::kImuNotGravity, {std::string("3.25")})})),
                 QString("IMU non analizzata: IMU: accelerazione media 3,25 m/s² lontana dalla gravità "
                         "(sensore non fermo, o non in m/s²)"));
        QCOMPARE(qualityText(coded(quality_text::kHeightOutOfRange, {std::string("3.5")})),
                 QString("altezza 3,5 m fuori da 0,5–2,5 m"));
        // The norm groups of the built-in tables (the report's and the review's norm column).
        QCOMPARE(normGroupName("young"), QString("giovani adulti"));
        QCOMPARE(normGroupName("old"), QString("adulti anziani"));
        QCOMPARE(normGroupName("over-80"), QString("over-80"));  // another table's own id
        // On the review screen: a trial with a second off the plate.
        QTemporaryDir dir;
        SimulationParams sp;
        sp.duration_s = 30;
        Recording rec = simulate(sp);
        for (std::size_t i = 1000; i < 1100; ++i)
            rec.plates[0].fz[i] = 3.0 + 0.01 * static_cast<double>(i % 7);
        const QString uuid = studyWithOneTrial(dir.path(), rec, "");
        MainWindow w(dir.path());
        QVERIFY(w.review()->showTrial(w.study(), uuid));
        const auto* flags = w.review()->findChild<QLabel*>("qualityFlags");
        QVERIFY(flags);
        QVERIFY2(flags->text().contains("con forza verticale sotto") &&
                     flags->text().contains("(a 10,0–11,0 s)") &&
                     flags->text().contains("(esclusi: 0,0–11,0 s)"),
                 qPrintable(flags->text()));
        QVERIFY2(!flags->text().contains("vertical force"), qPrintable(flags->text()));
        // The measure table's numbers with decimal commas too (copied, they paste into an Italian
        // spreadsheet as numbers); the value behind them unchanged.
        const QTableWidget* t = w.review()->table();
        int commas = 0, points = 0;
        for (int r = 0; r < t->rowCount(); ++r)
            if (const QTableWidgetItem* v = t->item(r, 1); v && v->data(Qt::UserRole).isValid()) {
                commas += v->text().contains(',');
                points += v->text().contains('.');
                QCOMPARE(QLocale().toDouble(v->text()),
                         QLocale().toDouble(localNumber(v->data(Qt::UserRole).toDouble(), 'g', 5)));
            }
        QVERIFY2(commas > 50 && points == 0, qPrintable(QString("%1 %2").arg(commas).arg(points)));
        // The norm column too (mean ± SD of the patient's group, 76 years: older adults), as the
        // report gives it; it had decimal points and the table's group id.
        int normed = 0;
        for (int r = 0; r < t->rowCount(); ++r)
            if (const QTableWidgetItem* n = t->item(r, 3); n && n->text().contains(QStringLiteral(" ± "))) {
                ++normed;
                QVERIFY2(n->text().contains(',') && !n->text().contains('.') &&
                             n->text().endsWith(QStringLiteral("(adulti anziani)")),
                         qPrintable(n->text()));
            }
        QCOMPARE(normed, 3);  // area, velocity, mean power frequency
        // The logarithmic axes label powers of ten as such in Italian too: QCustomPlot typesets an
        // "e" label as 10ⁿ, and the Italian locale's "E" made the PSD axis read "1E-03".
        for (const char* name : {"spectrum", "diffusion"}) {
            QCustomPlot* p = w.review()->plot(name);
            p->replot();
            const QVector<QString> labels = p->yAxis->tickVectorLabels();
            QVERIFY2(labels.size() >= 2, name);
            for (const QString& l : labels)
                QVERIFY2(QRegularExpression("^1e[-+]\\d+$").match(l).hasMatch(),
                         qPrintable(name + (": " + l)));
        }
    }
};

QTEST_MAIN(TestItalian)
#include "tst_italian.moc"
