#pragma once

// A session's events as the session runner logs them: typed (core/clinical/session_event.hpp),
// with the English text the record keeps (app/session/event_text.hpp) and what the live view
// needs to say it in its own words (app/gui/live_event_text.cpp).

#include "core/clinical/session_event.hpp"
#include "core/trajectory/protocols.hpp"
#include "hardware/event.hpp"

#include <cstdint>
#include <string>

namespace genu::session {

struct LoggedEvent {
    double t = 0.0;
    std::uint64_t tick = 0;
    clinical::EventKind kind = clinical::EventKind::Event;
    clinical::AlarmPriority priority = clinical::AlarmPriority::None;
    clinical::SessionEventCode code = clinical::SessionEventCode::Unspecified;
    std::int64_t value = 0;     // code-specific, see clinical::SessionEventCode
    std::string text;           // English, as recorded
    std::uint32_t sequence = 0; // alarms: what acknowledge() takes; commands: the command's
    std::string stageName;      // Stage: the stage's name (set-up, test, warm-up, ...)
    int plannedRepetitions = 0; // Repetition: the exercise's repetitions
};

// A worker event as the session logs it, for a protocol of this type: an alarm of the worker's
// priority unless it only says what happened. The alarm's sequence is the runner's to give.
LoggedEvent loggedWorkerEvent(const hardware::Event& event, trajectory::ProtocolType type);

} // namespace genu::session
