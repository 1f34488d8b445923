#include "swaylab/ui/patient_page.h"

#include "swaylab/ui/report.h"

#include "swaylab/storage/atomic_file.h"
#include "swaylab/storage/exports.h"
#include "swaylab/ui/clinical_measures.h"
#include "swaylab/ui/measure_text.h"
#include "swaylab/ui/protocol.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QDate>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <map>
#include <tuple>

namespace swaylab {

PatientPage::PatientPage(QWidget* parent) : QWidget(parent) {
    setObjectName("patientPage");
    header_ = new QLabel(this);
    header_->setObjectName("demographics");
    header_->setTextFormat(Qt::RichText);
    header_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    header_->setWordWrap(true);
    history_ = new QTreeWidget(this);
    history_->setObjectName("trialHistory");
    history_->setAccessibleName(tr("Visits and trials"));
    setDisplayUnitsCm(true);
    history_->setAlternatingRowColors(true);
    history_->header()->setStretchLastSection(false);
    connect(history_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* it) {
        const QString uuid = it->data(0, Qt::UserRole).toString();
        if (!uuid.isEmpty()) emit trialActivated(uuid);
    });
    history_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(history_, &QWidget::customContextMenuRequested, this,
            [this](const QPoint& p) { showMenu(history_->viewport()->mapToGlobal(p)); });
    auto* setCond = new QAction(tr("Set condition…"), this);
    setCond->setObjectName("setConditionAction");
    setCond->setShortcut(Qt::Key_F2);
    setCond->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(setCond, &QAction::triggered, this, [this] {
        if (const QString u = selectedTrial(); !u.isEmpty()) askCondition(u);
    });
    auto* del = deleteAction_ = new QAction(tr("Delete trial…"), this);
    del->setObjectName("deleteTrialAction");
    del->setShortcut(QKeySequence::Delete);
    del->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(del, &QAction::triggered, this, [this] {
        if (const QString u = selectedTrial(); !u.isEmpty()) deleteTrial(u);
    });
    history_->addAction(setCond);
    history_->addAction(del);
    summary_ = new QLabel(this);
    summary_->setObjectName("sessionSummary");
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(header_);
    lay->addWidget(history_, 1);
    lay->addWidget(summary_);
    header_->setText(tr("<i>Select a patient in the list.</i>"));
}

void PatientPage::show(Study* study, qint64 patientId) {
    if (study != study_) {
        try {
            canDelete_ = !study || study->canDelete();
        } catch (const std::exception&) {
            canDelete_ = false;
        }
        deleteAction_->setVisible(canDelete_);
    }
    study_ = study;
    id_ = patientId;
    refresh();
}

int PatientPage::trialCount() const {
    int n = 0;
    for (int i = 0; i < history_->topLevelItemCount(); ++i) n += history_->topLevelItem(i)->childCount();
    return n;
}

void PatientPage::refresh() {
    try {
        fill();
    } catch (const std::exception& e) {  // a registry server down: said in place, never a crash
        history_->clear();
        summary_->clear();
        header_->setText(tr("<i>The registry cannot be read now: %1</i>")
                             .arg(QString::fromStdString(e.what()).toHtmlEscaped()));
    }
}

void PatientPage::fill() {
    history_->clear();
    const auto p = study_ && id_ ? study_->patient(id_) : std::nullopt;
    if (!p) {
        header_->setText(tr("<i>Select a patient in the list.</i>"));
        summary_->clear();
        return;
    }
    const int age = ageYears(p->birth_date, QDate::currentDate());
    const double bmi = p->height_cm > 0 ? p->mass_kg / std::pow(p->height_cm / 100.0, 2) : 0;
    const QString sex = p->sex == "F" ? tr("female") : p->sex == "M" ? tr("male") : tr("sex not stated");
    header_->setText(
        tr("<h2>%1</h2><p>MRN <b>%2</b> · born %3 (%4 years) · %5 · %6 cm · %7 kg · BMI %8%9</p>")
            .arg(p->name.toHtmlEscaped(), p->mrn.toHtmlEscaped(),
                 dateInWords(QDate::fromString(p->birth_date, Qt::ISODate)))
            .arg(age >= 0 ? QString::number(age) : tr("?"))
            .arg(sex)
            .arg(QLocale().toString(p->height_cm))
            .arg(QLocale().toString(p->mass_kg))
            .arg(QLocale().toString(bmi, 'f', 1))
            .arg(p->notes.isEmpty() ? QString()
                                    : QStringLiteral("<br><i>%1</i>").arg(p->notes.toHtmlEscaped())));
    // Trials grouped by visit day, newest first.
    std::map<QString, std::vector<TrialRow>, std::greater<>> visits;
    for (const auto& t : study_->listTrials(id_)) visits[t.recorded_utc.left(10)].push_back(t);
    for (const auto& [day, trials] : visits) {
        auto* v = new QTreeWidgetItem(history_);
        QStringList protocols;
        auto protocolName = [](const QString& id) { return protocolLabel(id); };
        for (const auto& t : trials)
            if (!protocols.contains(protocolName(t.protocol))) protocols << protocolName(t.protocol);
        v->setText(0,
                   tr("Visit %1")
                       .arg(QLocale().toString(QDate::fromString(day, Qt::ISODate), QLocale::ShortFormat)));
        v->setText(1, protocols.join(", "));  // elided in its column; whole in the tooltip
        v->setToolTip(1, protocols.join("\n"));
        v->setText(2, tr("%n trial(s)", nullptr, static_cast<int>(trials.size())));
        QFont f = v->font(0);
        f.setBold(true);
        v->setFont(0, f);
        for (const auto& t : trials) {
            auto* it = new QTreeWidgetItem(v);
            it->setData(0, Qt::UserRole, t.uuid);
            const QString time =
                QDateTime::fromString(t.recorded_utc, Qt::ISODate).toLocalTime().toString("HH:mm:ss");
            // An import shows the file it came from ("import:BDS00001.txt").
            const QString file = t.device.startsWith("import:") ? t.device.mid(7) : QString();
            it->setText(0, file.isEmpty() ? time : tr("%1 · %2").arg(time, file));
            it->setToolTip(0, t.device);
            it->setText(1, protocolName(t.protocol));
            it->setText(2, conditionLabel(t.condition));
            if (t.condition.isEmpty()) {
                it->setForeground(2, QColor(150, 150, 150));
                it->setToolTip(2,
                               tr("No condition: not compared with norms, quotients or trends. F2 sets it."));
            }
            it->setText(3, QString::number(t.repetition));
            // A trial rejected in review (or redone) stays listed, greyed, with the reason.
            const bool rejected = t.review_status == QLatin1String("rejected");
            it->setText(4, rejected ? tr("%1 · rejected").arg(termLabel(t.status)) : termLabel(t.status));
            if (rejected) {
                for (int c = 0; c < 8; ++c) it->setForeground(c, QColor(140, 140, 140));
                it->setToolTip(4, tr("Rejected: %1").arg(t.review_reason));
            }
            it->setText(5, QLocale().toString(t.duration_s, 'f', 1));
            // The key sway measures in the display unit; none for the limits of stability.
            const QJsonObject s = QJsonDocument::fromJson(t.summary_json.toUtf8()).object();
            if (!isLosTrial(t.protocol, t.condition))
                for (const auto& [column, id, unit] :
                     {std::tuple{6, "cop.ellipse_area_95", "m^2"}, std::tuple{7, "cop.mean_velocity", "m/s"}})
                    if (s.contains(QLatin1String(id)))
                        it->setText(
                            column,
                            significant(displayValue(s[QLatin1String(id)].toDouble(), unit, cm_).value));
            if (t.status != QLatin1String("complete")) it->setForeground(4, QColor(170, 90, 0));
        }
    }
    history_->expandAll();
    // Session summary of the latest visit: Romberg quotients, sensory ratios, equilibrium scores
    // (medians of the repetitions, as the norms use them).
    {
        const auto all = study_->listTrials(id_);
        const SessionSummary sum = swaylab::sessionSummary(all, latestDay(all));
        const QStringList lines = sum.lines();
        summary_->setText(lines.isEmpty() ? QString()
                                          : tr("<b>Session summary, %1</b><br>%2")
                                                .arg(dateInWords(QDate::fromString(sum.day, Qt::ISODate)),
                                                     lines.join("<br>")));
    }
    for (int c = 0; c < history_->columnCount(); ++c) history_->resizeColumnToContents(c);
    // A visit's protocol list must not push the measures out of view.
    history_->setColumnWidth(1, std::min(history_->columnWidth(1), std::max(140, history_->width() / 6)));
}

void PatientPage::setDisplayUnitsCm(bool cm) {
    cm_ = cm;
    history_->setHeaderLabels({tr("Visit / trial"), tr("Protocol"), tr("Condition"), tr("Rep."), tr("Status"),
                               tr("Duration [s]"),
                               tr("Area 95 % [%1]").arg(displayValue(1.0, "m^2", cm).unit),
                               tr("Velocity [%1]").arg(displayValue(1.0, "m/s", cm).unit)});
    if (study_ && id_) refresh();
}

QString PatientPage::selectedTrial() const {
    const QTreeWidgetItem* it = history_->currentItem();
    return it ? it->data(0, Qt::UserRole).toString() : QString();
}

void PatientPage::contextMenuEvent(QContextMenuEvent* e) {
    showMenu(e->globalPos());
}

void PatientPage::showMenu(const QPoint& globalPos) {
    if (!study_ || !id_) return;
    const QString uuid = selectedTrial();
    QMenu menu(this);
    menu.setObjectName("trialMenu");
    if (!uuid.isEmpty()) {
        menu.addAction(tr("Open in review"), this, [this, uuid] { emit trialActivated(uuid); });
        menu.addAction(tr("Set condition…"), this, [this, uuid] { askCondition(uuid); })
            ->setShortcut(Qt::Key_F2);
        menu.addAction(tr("Export as CSV…"), this, [this, uuid] {
            const QString path =
                QFileDialog::getSaveFileName(this, tr("Export trial"), uuid + ".csv", tr("CSV (*.csv)"));
            if (!path.isEmpty()) exportTrial(uuid, path);
        });
        if (canDelete_) {
            menu.addSeparator();
            menu.addAction(tr("Delete trial…"), this, [this, uuid] { deleteTrial(uuid); })
                ->setShortcut(QKeySequence::Delete);
        }
    }
    if (canDelete_) {
        auto* restore = menu.addAction(tr("Restore a deleted trial…"), this, [this] { askRestore(); });
        restore->setEnabled(!study_->deletedTrials(id_).empty());
    }
    menu.exec(globalPos);
}

void PatientPage::askCondition(const QString& uuid) {
    const auto t = study_ ? study_->trial(uuid) : std::nullopt;
    if (!t) return;
    QStringList ids = knownConditions(), labels;
    ids.prepend(QString());
    for (const QString& id : ids) labels << conditionLabel(id);
    bool ok = false;
    const int current = std::max<qsizetype>(0, ids.indexOf(t->condition));
    const QString choice = QInputDialog::getItem(this, tr("Condition"), tr("Condition of this trial:"),
                                                 labels, static_cast<int>(current), false, &ok);
    if (!ok) return;
    setCondition(uuid, ids[labels.indexOf(choice)]);
}

bool PatientPage::setCondition(const QString& uuid, const QString& condition) {
    try {
        study_->setTrialCondition(uuid, condition);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Condition"), QString::fromStdString(e.what()));
        return false;
    }
    refresh();
    emit trialsChanged();
    return true;
}

bool PatientPage::deleteTrial(const QString& uuid, bool ask) {
    if (!canDelete_) return false;
    const auto t = study_ ? study_->trial(uuid) : std::nullopt;
    if (!t) return false;
    if (ask &&
        QMessageBox::question(this, tr("Delete trial"),
                              tr("Delete the trial of %1 (%2, repetition %3)? It can be restored later.")
                                  .arg(t->recorded_utc.left(10), conditionLabel(t->condition))
                                  .arg(t->repetition)) != QMessageBox::Yes)
        return false;
    try {
        study_->deleteTrial(uuid);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Delete trial"), QString::fromStdString(e.what()));
        return false;
    }
    refresh();
    emit trialsChanged();
    return true;
}

void PatientPage::askRestore() {
    const auto deleted = study_->deletedTrials(id_);
    QStringList items;
    for (const auto& t : deleted)
        items << tr("%1 · %2 · repetition %3")
                     .arg(t.recorded_utc.left(16).replace('T', ' '), conditionLabel(t.condition))
                     .arg(t.repetition);
    bool ok = false;
    const QString choice =
        QInputDialog::getItem(this, tr("Restore trial"), tr("Deleted trial:"), items, 0, false, &ok);
    if (ok && !choice.isEmpty()) restoreTrial(deleted[static_cast<std::size_t>(items.indexOf(choice))].uuid);
}

bool PatientPage::restoreTrial(const QString& uuid) {
    try {
        study_->restoreTrial(uuid);
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Restore trial"), QString::fromStdString(e.what()));
        return false;
    }
    refresh();
    emit trialsChanged();
    return true;
}

bool PatientPage::exportTrial(const QString& uuid, const QString& csvPath) {
    try {
        const TrialFileContents c =
            readTrialFile(study_->trialPath(uuid).toStdString(), true, TrialSource::OwnStudy);
        AnalysisOptions ao;
        ao.conventions = Conventions::fromDescription(c.conventions);
        writeFileAtomically(csvPath.toStdString(), trialCsv(c.recording, analyze(c.recording, ao)));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Export trial"), QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

}  // namespace swaylab
