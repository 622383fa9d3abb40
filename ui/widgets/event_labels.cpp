#include "ui/widgets/event_labels.hpp"

namespace genu::ui {

QString EventLabels::kind(clinical::EventKind kind)
{
    switch (kind) {
    case clinical::EventKind::Event:
        return tr("event");
    case clinical::EventKind::Alarm:
        return tr("alarm");
    case clinical::EventKind::Stage:
        return tr("stage");
    case clinical::EventKind::Annotation:
        return tr("annotation");
    }
    return tr("event");
}

QString EventLabels::priority(clinical::AlarmPriority priority)
{
    switch (priority) {
    case clinical::AlarmPriority::None:
        return tr("none");
    case clinical::AlarmPriority::Low:
        return tr("low");
    case clinical::AlarmPriority::Medium:
        return tr("medium");
    case clinical::AlarmPriority::High:
        return tr("high");
    }
    return tr("none");
}

} // namespace genu::ui
