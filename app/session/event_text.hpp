#pragma once

// The English words of a session's events, in one place. The session runner writes them into the
// record (and the logs and reports read them there); the live view translates these same sources
// (context genu::gui::LiveEventText, app/gui/live_event_text.cpp), so the two cannot drift apart.

#include "core/safety/safety_supervisor.hpp"
#include "core/trajectory/protocols.hpp"

#include <string>

namespace genu::session {

// What the robot does in this supervisor state, for the event list.
const char* stateText(safety::SafetyState state) noexcept;
// The name of stage `stage` (0-based) of a protocol of this type.
const char* stageName(trajectory::ProtocolType type, int stage) noexcept;
// A number as the texts write it: fixed point with this many decimals ("4.27").
std::string decimal(double value, int decimals);

} // namespace genu::session
