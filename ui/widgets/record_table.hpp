#pragma once

// The look and keys of the record lists (patients, a patient's sessions, protocols): whole rows,
// one at a time, read-only, alternating rows, Tab leaves the table instead of walking its cells.

class QTableView;

namespace genu::ui {

void configureRecordTable(QTableView* table);

} // namespace genu::ui
