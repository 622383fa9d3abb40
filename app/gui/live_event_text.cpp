#include "app/gui/live_event_text.hpp"

#include "app/session/event_text.hpp"
#include "hardware/command.hpp"

#include <QCoreApplication>

namespace genu::gui {

namespace {

constexpr const char* kContext = "genu::gui::LiveEventText";

// The runner's fixed texts and the command names, for lupdate: they are looked up at run time.
// (The state texts and stage names are marked where they are written, app/session/event_text.cpp.)
[[maybe_unused]] constexpr const char* kFixedTexts[] = {
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "the recorder caught up"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "the recorder writes again; resume when ready"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText",
        "recording backlog: the exercise holds until the recorder catches up"),
    // command names (hardware::commandTypeName)
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "start"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "pause"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "resume"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "stop"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "emergency-stop"),
};

QString translated(const std::string& text)
{
    return QCoreApplication::translate(kContext, text.c_str());
}

} // namespace

std::string liveEventText(const session::LoggedEvent& event)
{
    using clinical::SessionEventCode;
    switch (event.code) {
    case SessionEventCode::Command: {
        const char* name =
            hardware::commandTypeName(static_cast<hardware::CommandType>(event.value));
        return QCoreApplication::translate(
            "genu::gui::LiveEventText", "the worker received %1 (#%2)")
            .arg(translated(name))
            .arg(event.sequence)
            .toStdString();
    }
    case SessionEventCode::Stage:
        return QCoreApplication::translate("genu::gui::LiveEventText", "stage %1: %2")
            .arg(event.value)
            .arg(translated(event.stageName))
            .toStdString();
    case SessionEventCode::Repetition:
        return QCoreApplication::translate(
            "genu::gui::LiveEventText", "repetition %1 of %2 completed")
            .arg(event.value)
            .arg(event.plannedRepetitions)
            .toStdString();
    case SessionEventCode::StateChanged:
        return translated(session::stateText(static_cast<safety::SafetyState>(event.value)))
            .toStdString();
    default:
        // The fixed texts translate as they are; texts with details (alarms, annotations) stay
        // as written.
        return translated(event.text).toStdString();
    }
}

} // namespace genu::gui
