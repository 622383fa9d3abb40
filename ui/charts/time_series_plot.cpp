#include "ui/charts/time_series_plot.hpp"

#include "ui/charts/charts_time_series_plot.hpp"

namespace genu::ui {

// The one place that names the chart library (and, beside this file, the moc of the interface).
TimeSeriesPlot* createTimeSeriesPlot(QWidget* parent)
{
    return new ChartsTimeSeriesPlot(parent);
}

} // namespace genu::ui
