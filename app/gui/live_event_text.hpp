#pragma once

// The text of a session event as the live view shows it, in the GUI's language. The session's
// record keeps the runner's English text (one language in the clinic's audit and exports); the
// events a therapist reads during the session are translated here from their code and values.

#include "app/session/session_runner.hpp"

#include <string>

namespace genu::gui {

std::string liveEventText(const session::LoggedEvent& event);

} // namespace genu::gui
