#pragma once

// The names and the English lines of the safety supervisor's states, commands, faults and events,
// for logs, the CLI's tables and the record (stable names: the CLI's --json and the summaries use
// them).

#include "core/safety/safety_types.hpp"

#include <string>

namespace genu::safety {

const char* safetyStateName(SafetyState state) noexcept;
const char* safetyFaultName(SafetyFault fault) noexcept;
const char* safetyCommandName(SafetyCommand command) noexcept;

// One readable line for the event log and the GUI, e.g. "fault tracking-error on q23: 10.4 mm > 10
// mm". Allocates: not for the real-time path (the GUI thread formats what the events ring carries).
std::string describeSafetyEvent(const SafetyEvent& event);

} // namespace genu::safety
