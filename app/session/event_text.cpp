#include "app/session/event_text.hpp"

#include <QtGlobal>

#include <cstdio>

namespace genu::session {

// lupdate reads the sources below for the live view's context; at run time they are plain English.

namespace {

bool clinicalTest(trajectory::ProtocolType type) noexcept
{
    return type == trajectory::ProtocolType::Lachman ||
        type == trajectory::ProtocolType::PivotShift;
}

} // namespace

const char* stateText(safety::SafetyState state) noexcept
{
    using safety::SafetyState;
    switch (state) {
    case SafetyState::Transferring:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "moving to the path");
    case SafetyState::Running:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "running");
    case SafetyState::Pausing:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "pausing");
    case SafetyState::Paused:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "paused (holding on the path)");
    case SafetyState::Stopping:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "stopping");
    case SafetyState::Stopped:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "stopped (holding)");
    case SafetyState::EmergencyStopping:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "emergency stop");
    case SafetyState::EmergencyStopped:
        return QT_TRANSLATE_NOOP(
            "genu::gui::LiveEventText", "emergency stopped (holding); acknowledge to go on");
    case SafetyState::Fault:
        return QT_TRANSLATE_NOOP(
            "genu::gui::LiveEventText", "fault: the supervisor holds; acknowledge the alarm");
    case SafetyState::Held:
        return QT_TRANSLATE_NOOP(
            "genu::gui::LiveEventText", "held: resume re-plans from here, or end the session");
    case SafetyState::Completed:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "protocol completed");
    case SafetyState::Idle:
        return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "idle");
    }
    return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "idle");
}

const char* stageName(trajectory::ProtocolType type, int stage) noexcept
{
    if (clinicalTest(type)) {
        switch (stage) {
        case 0:
            return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "set-up");
        case 1:
            return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "test");
        default:
            return QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "back to neutral");
        }
    }
    return stage == 0 ? QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "warm-up")
                      : QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "exercise");
}

std::string decimal(double value, int decimals)
{
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

} // namespace genu::session
