#pragma once

// A session event as the tests add them (SessionRepository::addEvent), in one line.

#include "core/clinical/session_event.hpp"

#include <string>
#include <utility>

namespace genu::test {

inline clinical::SessionEvent sessionEvent(double t, clinical::EventKind kind,
    clinical::AlarmPriority priority, clinical::SessionEventCode code, std::string text)
{
    clinical::SessionEvent e;
    e.t = t;
    e.kind = kind;
    e.priority = priority;
    e.code = code;
    e.text = std::move(text);
    return e;
}

inline clinical::SessionEvent annotation(double t, std::string text)
{
    return sessionEvent(t, clinical::EventKind::Annotation, clinical::AlarmPriority::None,
        clinical::SessionEventCode::Annotation, std::move(text));
}

inline clinical::SessionEvent highAlarm(double t, std::string text)
{
    return sessionEvent(t, clinical::EventKind::Alarm, clinical::AlarmPriority::High,
        clinical::SessionEventCode::SafetyLimit, std::move(text));
}

} // namespace genu::test
