#pragma once

// The review's summary of one session (ui/reports/session_summary.hpp, the figures the report
// prints too): who, which side and estimator, duration, repetitions, tracking MAE, RV of the
// control action and peak force per actuator, the leg's mass as weighed, alarms, saturation; and
// the tracking error per stage and actuator.

#include "core/clinical/session_record.hpp"
#include "ui/reports/session_summary.hpp"

#include <QWidget>

class QTableWidget;

namespace genu::ui {

class SessionSummaryTab : public QWidget {
    Q_OBJECT
public:
    explicit SessionSummaryTab(QWidget* parent = nullptr);

    void show(const clinical::SessionRecord& session, const SessionSummary& summary);
    QTableWidget& table() const noexcept { return *summary_; }

private:
    QTableWidget* summary_ = nullptr;
    QTableWidget* stages_ = nullptr;
};

} // namespace genu::ui
