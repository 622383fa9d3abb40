// The live log's texts in the GUI's language, from the event's code and values; the record's own
// English text where nothing is translated.
#include "app/gui/live_event_text.hpp"
#include "ui/shell/language.hpp"

#include <QApplication>

#include <gtest/gtest.h>

namespace genu::gui {
namespace {

session::LoggedEvent event(const std::string& code, const std::string& text, std::int64_t value = 0,
    std::uint32_t sequence = 0)
{
    session::LoggedEvent e;
    e.code = code;
    e.text = text;
    e.value = value;
    e.sequence = sequence;
    return e;
}

class LiveEventText : public ::testing::Test {
protected:
    void TearDown() override
    {
        ui::installLanguage(*QApplication::instance(), QStringLiteral("en"));
    }
};

TEST_F(LiveEventText, EnglishIsTheRecordsTextAndSpanishIsTranslatedFromTheCodeAndValues)
{
    const session::LoggedEvent command = event("command", "the worker received pause (#2)", 1, 2);
    const session::LoggedEvent stage = event("stage", "stage 1: exercise", 1);
    const session::LoggedEvent state = event("state_paused", "paused (holding on the path)");
    const session::LoggedEvent repetition = event("repetition", "repetition 3 of 10 completed");
    const session::LoggedEvent alarm =
        event("safety_limit", "safety limit: tracking-error; the supervisor holds the robot");

    ASSERT_TRUE(ui::installLanguage(*QApplication::instance(), QStringLiteral("en")));
    for (const session::LoggedEvent& e : {command, stage, state, repetition, alarm}) {
        EXPECT_EQ(liveEventText(e), e.text);
    }

    ASSERT_TRUE(ui::installLanguage(*QApplication::instance(), QStringLiteral("es")));
    EXPECT_EQ(liveEventText(command), "el controlador recibió pausa (n.º 2)");
    EXPECT_EQ(liveEventText(stage), "etapa 1: ejercicio");
    EXPECT_EQ(liveEventText(state), "en pausa (sujeto en la trayectoria)");
    EXPECT_EQ(liveEventText(repetition), "repetición 3 de 10 completada");
    // Texts with details stay as the record has them.
    EXPECT_EQ(liveEventText(alarm), alarm.text);
}

} // namespace
} // namespace genu::gui
