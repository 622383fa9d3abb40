#pragma once

// The live view's plots (clinical.md "Running a session"): tracking error per actuator (mm), the
// estimated leg mass (kg) with its 95 % band, actuator forces against the drive limits, the pose
// against the planned reference (the x-z trace and the two angles; in an active exercise the
// patient's effort along the path with its 95 % band takes the angles' place,
// docs/active-exercises.md). Each channel keeps the last
// window of samples in a TimeWindow; once per frame every plot gets its series replaced and
// decimated to its pixel columns (architecture.md, GUI ring).

#include "core/clinical/leg_mass_scale.hpp"
#include "core/telemetry/sample.hpp"
#include "ui/charts/time_window.hpp"
#include "ui/services/protocol_service.hpp"

#include <QWidget>

class QGridLayout;

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace genu::ui {

class TimeSeriesPlot;

class LiveCharts : public QWidget {
    Q_OBJECT
public:
    explicit LiveCharts(QWidget* parent = nullptr);

    // Before a session: how many samples a window holds (rate x window), the drive limits, the
    // mapping of the first estimate to kilograms and the planned path (the reference drawn).
    void configure(double rateHz, double windowS, const std::array<double, 4>& forceLimitN,
        clinical::LegMassScale legMass, std::vector<PlannedPoint> planned);
    void setLegMassScale(clinical::LegMassScale legMass) noexcept { legMass_ = legMass; }
    void setForceLimits(const std::array<double, 4>& forceLimitN);
    // An active exercise: the effort plot instead of the angles.
    void showEffort(bool show);
    void clear();
    // The widget in the grid's sixth cell (the page's loop health and event log).
    void setSidePanel(QWidget* panel);

    // Thread: GUI. Appends samples to the windows (no allocation).
    void push(std::span<const telemetry::Sample> samples) noexcept;
    // Replaces every plot's series (once per frame) when samples arrived since the last call.
    void flush();

    TimeSeriesPlot* trackingErrorPlot() const noexcept { return tracking_; }
    TimeSeriesPlot* legMassPlot() const noexcept { return legMassPlot_; }
    TimeSeriesPlot* forcePlot() const noexcept { return force_; }
    TimeSeriesPlot* pathPlot() const noexcept { return path_; }
    TimeSeriesPlot* anglePlot() const noexcept { return angle_; }
    TimeSeriesPlot* effortPlot() const noexcept { return effort_; }

private:
    void setReferenceUpTo(double t);

    QGridLayout* grid_ = nullptr;
    TimeSeriesPlot* tracking_ = nullptr;
    TimeSeriesPlot* legMassPlot_ = nullptr;
    TimeSeriesPlot* force_ = nullptr;
    TimeSeriesPlot* path_ = nullptr;
    TimeSeriesPlot* angle_ = nullptr;
    TimeSeriesPlot* effort_ = nullptr;
    int legMassBand_ = 0;
    int effortBand_ = 0;

    std::array<TimeWindow, 4> error_;
    std::array<TimeWindow, 4> tau_; // % of each drive's limit, or N while the limits are unknown
    std::array<double, 4> forceScale_{1.0, 1.0, 1.0, 1.0}; // per N
    TimeWindow mass_;
    TimeWindow massLow_;
    TimeWindow massHigh_;
    TimeWindow trace_; // measured x-z (mm)
    TimeWindow theta_;
    TimeWindow psi_;
    TimeWindow effortN_; // NaN where the force along the path is not defined
    TimeWindow effortLow_;
    TimeWindow effortHigh_;
    std::vector<PlannedPoint> planned_;
    std::vector<QPointF> plannedTrace_; // mm
    std::vector<QPointF> plannedTheta_; // deg over t
    std::vector<QPointF> plannedPsi_;
    clinical::LegMassScale legMass_;
    double windowS_ = 10.0;
    double latestT_ = 0.0;
    bool pending_ = false;
};

} // namespace genu::ui
