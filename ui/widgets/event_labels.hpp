#pragma once

// The words the review, the report and the live view show for a session event's stored kind and
// priority, translatable, in one place so that the table, the PDF and the banner agree.

#include "core/clinical/session_event.hpp"

#include <QCoreApplication>
#include <QString>

namespace genu::ui {

class EventLabels {
    Q_DECLARE_TR_FUNCTIONS(EventLabels)

public:
    static QString kind(clinical::EventKind kind);
    static QString priority(clinical::AlarmPriority priority);
};

} // namespace genu::ui
