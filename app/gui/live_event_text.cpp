#include "app/gui/live_event_text.hpp"

#include "hardware/command.hpp"

#include <QCoreApplication>

#include <cstdio>

namespace genu::gui {

namespace {

constexpr const char* kContext = "genu::gui::LiveEventText";

// Every fixed text and name the runner writes, for lupdate: they are looked up at run time.
[[maybe_unused]] constexpr const char* kFixedTexts[] = {
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "moving to the path"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "running"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "pausing"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "paused (holding on the path)"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "stopping"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "stopped (holding)"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "emergency stop"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "emergency stopped (holding)"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "fault: the supervisor holds"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "protocol completed"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "idle"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "the recorder caught up"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "the recorder writes again; resume when ready"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText",
        "recording backlog: the exercise holds until the recorder catches up"),
    // stage names
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "set-up"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "test"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "back to neutral"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "warm-up"),
    QT_TRANSLATE_NOOP("genu::gui::LiveEventText", "exercise"),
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
    if (event.code == "command") {
        const char* name =
            hardware::commandTypeName(static_cast<hardware::CommandType>(event.value));
        return QCoreApplication::translate(
            "genu::gui::LiveEventText", "the worker received %1 (#%2)")
            .arg(translated(name))
            .arg(event.sequence)
            .toStdString();
    }
    if (event.code == "stage") {
        const std::size_t colon = event.text.find(": ");
        const std::string name =
            colon == std::string::npos ? event.text : event.text.substr(colon + 2);
        return QCoreApplication::translate("genu::gui::LiveEventText", "stage %1: %2")
            .arg(event.value)
            .arg(translated(name))
            .toStdString();
    }
    if (event.code == "repetition") {
        int done = 0;
        int of = 0;
        if (std::sscanf(event.text.c_str(), "repetition %d of %d", &done, &of) == 2) {
            return QCoreApplication::translate(
                "genu::gui::LiveEventText", "repetition %1 of %2 completed")
                .arg(done)
                .arg(of)
                .toStdString();
        }
        return event.text;
    }
    // The fixed texts translate as they are; texts with details (alarms, annotations) stay as
    // written.
    return translated(event.text).toStdString();
}

} // namespace genu::gui
