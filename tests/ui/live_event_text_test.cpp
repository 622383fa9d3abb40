#include "app/gui/live_event_text.hpp"
#include "app/session/event_text.hpp"
#include "ui/shell/language.hpp"

#include <QApplication>

#include <gtest/gtest.h>

namespace genu::gui {
namespace {

using clinical::SessionEventCode;

session::LoggedEvent event(SessionEventCode code, const std::string& text, std::int64_t value = 0,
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
    const session::LoggedEvent command =
        event(SessionEventCode::Command, "the worker received pause (#2)", 1, 2);
    session::LoggedEvent stage = event(SessionEventCode::Stage, "stage 1: exercise", 1);
    stage.stageName = "exercise";
    const session::LoggedEvent state = event(SessionEventCode::StateChanged,
        "paused (holding on the path)", static_cast<std::int64_t>(safety::SafetyState::Paused));
    session::LoggedEvent repetition =
        event(SessionEventCode::Repetition, "repetition 3 of 10 completed", 3);
    repetition.plannedRepetitions = 10;
    const session::LoggedEvent alarm = event(SessionEventCode::SafetyLimit,
        "safety limit: tracking-error; the supervisor holds the robot");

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

TEST_F(LiveEventText, EveryStateTheRunnerNamesIsTranslatedFromItsCode)
{
    // The state texts are written once (app/session/event_text.cpp) and read by both: a new or
    // changed sentence without a Spanish translation fails here, not silently in the clinic.
    ASSERT_TRUE(ui::installLanguage(*QApplication::instance(), QStringLiteral("es")));
    using safety::SafetyState;
    for (const SafetyState s : {SafetyState::Idle, SafetyState::Transferring, SafetyState::Running,
             SafetyState::Pausing, SafetyState::Paused, SafetyState::Stopping, SafetyState::Stopped,
             SafetyState::EmergencyStopping, SafetyState::EmergencyStopped, SafetyState::Fault,
             SafetyState::Completed, SafetyState::Held}) {
        const std::string english = session::stateText(s);
        const std::string spanish = liveEventText(
            event(SessionEventCode::StateChanged, english, static_cast<std::int64_t>(s)));
        EXPECT_NE(spanish, english) << "no Spanish for the state text '" << english << "'";
        EXPECT_FALSE(spanish.empty());
    }
    for (const auto type :
        {trajectory::ProtocolType::Lachman, trajectory::ProtocolType::FlexionExtension}) {
        for (int stage = 0; stage < 3; ++stage) {
            session::LoggedEvent e = event(SessionEventCode::Stage, "", stage);
            e.stageName = session::stageName(type, stage);
            EXPECT_EQ(liveEventText(e).find(e.stageName), std::string::npos)
                << "no Spanish for the stage name '" << e.stageName << "'";
        }
    }
}

} // namespace
} // namespace genu::gui
