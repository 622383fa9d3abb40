#include "ui/review/session_summary_tab.hpp"

#include "ui/review/review_widgets.hpp"

#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace genu::ui {

SessionSummaryTab::SessionSummaryTab(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    summary_ = makeReviewTable(QStringLiteral("reviewSummary"), {tr("Quantity"), tr("Value")});
    summary_->setSelectionMode(QAbstractItemView::NoSelection);
    stages_ = makeReviewTable(QStringLiteral("reviewStages"),
        {tr("Stage"), tr("From (s)"), tr("To (s)"), tr("MAE q13 (mm)"), tr("MAE q23 (mm)"),
            tr("MAE q33 (mm)"), tr("MAE q42 (mm)")});
    stages_->setSelectionMode(QAbstractItemView::NoSelection);
    layout->addWidget(summary_, 3);
    layout->addWidget(new QLabel(tr("Tracking error per stage and actuator")));
    layout->addWidget(stages_, 2);
}

void SessionSummaryTab::show(const clinical::SessionRecord& session, const SessionSummary& s)
{
    const QString legMass = legMassText(s);
    auto perActuator = [](const std::array<double, 4>& v, int decimals) {
        return QStringLiteral("%1 / %2 / %3 / %4")
            .arg(reviewNumber(v[0], decimals), reviewNumber(v[1], decimals),
                reviewNumber(v[2], decimals), reviewNumber(v[3], decimals));
    };
    std::vector<QStringList> rows{
        {tr("Therapist"), QString::fromStdString(session.therapist)},
        {tr("Side"), QString::fromStdString(session.side)},
        {tr("Estimator"), QString::fromStdString(session.estimator)},
        {tr("Duration"), tr("%1 s").arg(reviewNumber(s.durationS, 1))},
        {tr("Samples"), QString::number(s.samples)},
        {tr("Completed repetitions"),
            s.repetitions ? QString::number(*s.repetitions) : tr("not recorded")},
        {tr("Tracking MAE q13/q23/q33/q42"), tr("%1 mm").arg(perActuator(s.maeMm, 3))},
        {tr("RV of the control action q13/q23/q33/q42"), tr("%1 N").arg(perActuator(s.rvN, 3))},
        {tr("Peak force q13/q23/q33/q42"), tr("%1 N").arg(perActuator(s.peakForceN, 0))},
        {tr("Leg mass"), legMass},
        {tr("Alarms"), tr("%1 (%2 high priority)").arg(s.alarms).arg(s.highAlarms)},
        {tr("Saturated ticks"), QString::number(s.saturatedSamples)},
    };
    if (const QString effort = effortText(s); !effort.isEmpty()) {
        rows.insert(rows.begin() + 10, {tr("Patient effort along the path"), effort});
    }
    if (const QString guidance = guidanceText(s); !guidance.isEmpty()) {
        rows.insert(rows.begin() + 10, {tr("Guidance"), guidance});
    }
    if (const QString isokinetic = isokineticText(s); !isokinetic.isEmpty()) {
        rows.insert(rows.begin() + 10, {tr("Isokinetic load range"), isokinetic});
    }
    summary_->setRowCount(static_cast<int>(rows.size()));
    for (std::size_t r = 0; r < rows.size(); ++r) {
        setReviewRow(summary_, static_cast<int>(r), rows[r]);
    }
    summary_->resizeColumnToContents(0);
    stages_->setRowCount(static_cast<int>(s.stages.size()));
    for (std::size_t r = 0; r < s.stages.size(); ++r) {
        const StageSummary& st = s.stages[r];
        setReviewRow(stages_, static_cast<int>(r),
            {QString::number(st.stage), reviewNumber(st.from, 2), reviewNumber(st.to, 2),
                reviewNumber(st.maeMm[0], 3), reviewNumber(st.maeMm[1], 3),
                reviewNumber(st.maeMm[2], 3), reviewNumber(st.maeMm[3], 3)});
    }
}

} // namespace genu::ui
