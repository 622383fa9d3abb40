#include "ui/charts/time_series_plot.hpp"

#include "ui/charts/charts_time_series_plot.hpp"
#include "ui/charts/painter_time_series_plot.hpp"

namespace genu::ui {

// The one place that chooses a renderer (and, beside this file, the moc of the interface).
TimeSeriesPlot* createTimeSeriesPlot(QWidget* parent, PlotRefresh refresh)
{
    if (refresh == PlotRefresh::PerFrame) {
        return new PainterTimeSeriesPlot(parent);
    }
    return new ChartsTimeSeriesPlot(parent);
}

} // namespace genu::ui
