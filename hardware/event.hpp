#pragma once

// What the worker tells the GUI, through the events ring (worker -> GUI): alarms, faults, stage
// changes. The GUI thread logs and shows them; faults are also latched in the worker's atomics, so
// a full events ring cannot hide one.

#include <cstdint>
#include <type_traits>

namespace genu::hardware {

// Alarm priority in the sense of IEC 60601-1-8: high = immediate response needed, medium = prompt
// response, low = awareness. Informational events (a stage change) are low.
enum class EventPriority : std::uint8_t { Low, Medium, High };

enum class EventCode : std::uint16_t {
    StageChanged,       // value: the new stage index
    CommandReceived,    // value: the CommandType, sequence: the command's
    RecordingBacklog,   // the recording ring is nearly full: the exercise goes to a controlled hold
    RecordingRecovered, // the recorder caught up
    RecordingLost,      // a sample could not be recorded (value: samples lost so far)
    RobotFault,         // the backend latched a fault (value: the RobotFault)
    SafetyLimit,        // a limit of the safety supervisor (value: which SafetyFault)
    LoopStall,    // the loop was interrupted and the exercise went on (value: the interruption, us)
    Acknowledged, // a fault or emergency stop was acknowledged; holding (value: the SafetyFault, 0:
                  // e-stop)
    CommandRefused,  // a command the state does not allow (value: CommandType | SafetyState << 8)
    EstimateReset,   // the leg estimate went back to its prior (the therapist's command)
    DrivesDisabled,  // the supervisor turned the drives off, brakes on (value: which SafetyFault)
    GuidanceChanged, // the therapist set a guided exercise's guidance (value: percent)
    Brakes,          // value 1: the brakes went on, the held platform standing still; 0: released
};

const char* eventCodeName(EventCode code) noexcept;
// The priority an event of this code carries unless its producer knows better.
EventPriority defaultPriority(EventCode code) noexcept;

struct Event {
    std::uint64_t tick = 0; // worker tick that raised it
    double t = 0.0;         // s since the session started
    EventCode code = EventCode::StageChanged;
    EventPriority priority = EventPriority::Low;
    std::uint32_t sequence = 0; // the command this answers, 0 when none
    std::int64_t value = 0;     // code-specific, see EventCode
};

static_assert(std::is_trivially_copyable_v<Event>);

} // namespace genu::hardware
