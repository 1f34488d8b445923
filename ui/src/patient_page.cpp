#include "swaylab/ui/patient_page.h"

#include "swaylab/ui/report.h"

#include <QDate>
#include <QHeaderView>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QTreeWidget>
#include <QVBoxLayout>
#include <map>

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
    history_->setHeaderLabels({tr("Visit / trial"), tr("Protocol"), tr("Condition"), tr("Rep."), tr("Status"),
                               tr("Duration [s]"), tr("Area 95 % [cm²]"), tr("Velocity [cm/s]")});
    history_->setAlternatingRowColors(true);
    history_->header()->setStretchLastSection(false);
    connect(history_, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* it) {
        const QString uuid = it->data(0, Qt::UserRole).toString();
        if (!uuid.isEmpty()) emit trialActivated(uuid);
    });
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
            .arg(p->name.toHtmlEscaped(), p->mrn.toHtmlEscaped(), p->birth_date)
            .arg(age >= 0 ? QString::number(age) : tr("?"))
            .arg(sex)
            .arg(p->height_cm)
            .arg(p->mass_kg)
            .arg(bmi, 0, 'f', 1)
            .arg(p->notes.isEmpty() ? QString()
                                    : QStringLiteral("<br><i>%1</i>").arg(p->notes.toHtmlEscaped())));
    // Trials grouped by visit day, newest first.
    std::map<QString, std::vector<TrialRow>, std::greater<>> visits;
    for (const auto& t : study_->listTrials(id_)) visits[t.recorded_utc.left(10)].push_back(t);
    for (const auto& [day, trials] : visits) {
        auto* v = new QTreeWidgetItem(history_);
        QStringList protocols;
        for (const auto& t : trials)
            if (!protocols.contains(protocolNames_.value(t.protocol, t.protocol)))
                protocols << protocolNames_.value(t.protocol, t.protocol);
        v->setText(0, tr("Visit %1").arg(day));
        v->setText(1, protocols.join(", "));
        v->setText(2, tr("%n trial(s)", nullptr, static_cast<int>(trials.size())));
        QFont f = v->font(0);
        f.setBold(true);
        v->setFont(0, f);
        for (const auto& t : trials) {
            auto* it = new QTreeWidgetItem(v);
            it->setData(0, Qt::UserRole, t.uuid);
            it->setText(
                0, QDateTime::fromString(t.recorded_utc, Qt::ISODate).toLocalTime().toString("HH:mm:ss"));
            it->setText(1, protocolNames_.value(t.protocol, t.protocol));
            it->setText(2, t.condition);
            it->setText(3, QString::number(t.repetition));
            it->setText(4, t.status);
            it->setText(5, QString::number(t.duration_s, 'f', 1));
            const QJsonObject s = QJsonDocument::fromJson(t.summary_json.toUtf8()).object();
            if (s.contains("cop.ellipse_area_95"))
                it->setText(6, QString::number(s["cop.ellipse_area_95"].toDouble() * 1e4, 'f', 2));
            if (s.contains("cop.mean_velocity"))
                it->setText(7, QString::number(s["cop.mean_velocity"].toDouble() * 100, 'f', 2));
            if (t.status != QLatin1String("complete")) it->setForeground(4, QColor(170, 90, 0));
        }
    }
    history_->expandAll();
    // Session summary of the latest visit: Romberg quotients, sensory ratios, equilibrium scores
    // (medians of the repetitions, as the norms use them).
    try {
        const ReportData d = buildReport(*study_, id_, {}, ReportOptions{});
        summary_->setText(
            d.ratios.isEmpty()
                ? QString()
                : tr("<b>Session summary, %1</b><br>%2").arg(d.visitDate, d.ratios.join("<br>")));
    } catch (const std::exception&) {
        summary_->clear();
    }
    for (int c = 0; c < history_->columnCount(); ++c) history_->resizeColumnToContents(c);
}

}  // namespace swaylab
