#pragma once

// The review's re-analysis (issue 7 item 5, for research): the shown session's recording replayed
// offline through another estimator (RLS or WLS with its own settings), and the recorded and the
// replayed leg mass (with its band) plotted together.

#include "core/clinical/leg_mass_scale.hpp"
#include "core/control/estimator_replay.hpp"
#include "core/telemetry/sample.hpp"
#include "ui/services/session_history_service.hpp"

#include <QList>
#include <QWidget>

#include <optional>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSpinBox;

namespace genu::ui {

class TimeSeriesPlot;

class ReanalysisPanel : public QWidget {
    Q_OBJECT
public:
    explicit ReanalysisPanel(SessionHistoryService& history, QWidget* parent = nullptr);

    // The session shown; samples outlive the panel's use of them (the page holds them).
    void setSession(qint64 sessionId, const std::vector<telemetry::Sample>& samples,
        const clinical::LegMassScale& scale);
    // Replays the session through SETTINGS' estimator and plots it against the recorded one.
    void reanalyse(const control::ReplayEstimatorSettings& settings);
    // What the form says.
    control::ReplayEstimatorSettings settings() const;
    const std::optional<control::EstimateSeries>& result() const noexcept { return result_; }
    TimeSeriesPlot& plot() const noexcept { return *comparison_; }

private:
    void updateReanalysisControls();
    void plotComparison();

    SessionHistoryService& history_;
    std::optional<qint64> sessionId_;
    const std::vector<telemetry::Sample>* samples_ = nullptr;
    clinical::LegMassScale scale_;
    std::optional<control::EstimateSeries> result_;

    QComboBox* method_ = nullptr;
    QDoubleSpinBox* lambda_ = nullptr;
    QDoubleSpinBox* varianceThreshold_ = nullptr;
    QDoubleSpinBox* noise_ = nullptr;
    QDoubleSpinBox* sigma0_ = nullptr;
    QSpinBox* windowSize_ = nullptr;
    QDoubleSpinBox* errorThreshold_ = nullptr;
    QDoubleSpinBox* convergenceThreshold_ = nullptr;
    QDoubleSpinBox* conditionThreshold_ = nullptr;
    QDoubleSpinBox* velocityThreshold_ = nullptr;
    QList<QWidget*> rlsFields_;
    QList<QWidget*> wlsFields_;
    TimeSeriesPlot* comparison_ = nullptr;
    QLabel* reanalysisResult_ = nullptr;
};

} // namespace genu::ui
