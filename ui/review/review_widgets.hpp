#pragma once

// What the review's tabs share: their tables, number spin boxes, numbers in the locale, and the
// events as plot markers.

#include "core/clinical/session_event.hpp"
#include "ui/charts/time_series_plot.hpp"

#include <QColor>
#include <QString>
#include <QStringList>

#include <span>
#include <vector>

class QDoubleSpinBox;
class QTableWidget;

namespace genu::ui {

QTableWidget* makeReviewTable(const QString& objectName, const QStringList& headers);
void setReviewRow(QTableWidget* table, int row, const QStringList& cells);
QDoubleSpinBox* reviewSpin(
    double min, double max, double value, int decimals, const QString& suffix = {});
// In the user's locale, as every number of the review.
QString reviewNumber(double v, int decimals);
// The events as markers: high-priority alarms in IEC red, the rest in the palette's colour.
std::vector<PlotMarker> eventMarkers(std::span<const clinical::SessionEvent> events);

} // namespace genu::ui
