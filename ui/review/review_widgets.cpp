#include "ui/review/review_widgets.hpp"

#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLocale>
#include <QTableWidget>

namespace genu::ui {

QTableWidget* makeReviewTable(const QString& objectName, const QStringList& headers)
{
    auto* table = new QTableWidget(0, static_cast<int>(headers.size()));
    table->setObjectName(objectName);
    table->setHorizontalHeaderLabels(headers);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->verticalHeader()->hide();
    table->horizontalHeader()->setStretchLastSection(true);
    table->setAlternatingRowColors(true);
    return table;
}

void setReviewRow(QTableWidget* table, int row, const QStringList& cells)
{
    for (int c = 0; c < cells.size(); ++c) {
        table->setItem(row, c, new QTableWidgetItem(cells[c]));
    }
}

QDoubleSpinBox* reviewSpin(
    double min, double max, double value, int decimals, const QString& suffix)
{
    auto* s = new QDoubleSpinBox;
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setValue(value);
    s->setSuffix(suffix);
    s->setAccelerated(true);
    return s;
}

QString reviewNumber(double v, int decimals) { return QLocale().toString(v, 'f', decimals); }

std::vector<PlotMarker> eventMarkers(std::span<const clinical::SessionEvent> events)
{
    // IEC 60601-1-8 alarm colour for the markers of high-priority alarms; the palette's for the
    // rest.
    const QColor alarmRed(200, 0, 0);
    std::vector<PlotMarker> markers;
    markers.reserve(events.size());
    for (const clinical::SessionEvent& e : events) {
        markers.push_back(
            {e.t, QString::fromStdString(e.text), clinical::isHighAlarm(e) ? alarmRed : QColor()});
    }
    return markers;
}

} // namespace genu::ui
