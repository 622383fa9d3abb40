#pragma once

#include "ui/services/protocol_service.hpp"

#include <QWidget>

#include <vector>

namespace genu::ui {

class TimeSeriesPlot;

// The planned path of a protocol: the platform centre in the sagittal x-z plane, and the ankle
// (theta) and tibial (psi) angles over time.
class ProtocolPreview : public QWidget {
    Q_OBJECT

public:
    explicit ProtocolPreview(QWidget* parent = nullptr);

    void setPath(const std::vector<PlannedPoint>& path);
    void clear() { setPath({}); }
    std::size_t pointCount() const noexcept { return points_; }
    TimeSeriesPlot* pathPlot() const noexcept { return pathPlot_; }
    TimeSeriesPlot* anglePlot() const noexcept { return anglePlot_; }

private:
    TimeSeriesPlot* pathPlot_ = nullptr;
    TimeSeriesPlot* anglePlot_ = nullptr;
    std::size_t points_ = 0;
};

} // namespace genu::ui
