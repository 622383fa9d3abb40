#pragma once

// One entry of a session's event list, typed from the worker through the session runner into the
// database and the GUI. Kind, priority and code are stored as the stable names below (the
// database's session_events, the exports); the human text is made at the edge: in English by the
// session runner for the record, logs and reports, translated by the GUI for the live view. Nothing
// compares a sentence.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace genu::clinical {

enum class EventKind : std::uint8_t { Event, Alarm, Stage, Annotation };

// IEC 60601-1-8: high = immediate response needed, medium = prompt response, low = awareness; None
// for everything that is not an alarm.
enum class AlarmPriority : std::uint8_t { None, Low, Medium, High };

// What happened; `value` of SessionEvent says the detail, as noted per code.
enum class SessionEventCode : std::uint8_t {
    Unspecified,    // recorded before event codes (schema 4): only kind and text are known
    SessionStarted, // the session's first event: protocol, side, estimator, rate
    Annotation,     // a therapist's note
    Acknowledged,   // the therapist acknowledged an alarm (value: the alarm's sequence)
    Held,           // the worker holds after an acknowledgement (value: the SafetyFault, 0: e-stop)
    Stage,          // a new stage began (value: its index)
    Command,        // the worker received a command (value: the CommandType)
    CommandRefused, // a command the state did not allow (value: CommandType | SafetyState << 8)
    StateChanged,   // the supervisor's state changed (value: the SafetyState)
    Repetition,     // an exercise repetition completed (value: how many so far)
    EstimateReset,  // the therapist reset the leg estimate to its prior
    RecordingBacklog,   // the recording ring is nearly full: the exercise holds
    RecordingRecovered, // the recorder caught up
    RecordingLost,      // samples could not be recorded (value: lost so far)
    RecorderAlarm,      // the recorder cannot write: the exercise holds
    RecorderRecovered,  // the recorder writes again
    LoopStall,          // the control loop was interrupted (value: how long, us)
    RobotFault,         // the robot backend latched a fault (value: the RobotFault)
    SafetyLimit,        // a safety limit tripped (value: the SafetyFault)
    DrivesDisabled,     // the drives went off, brakes on (value: the SafetyFault)
    GuidanceChanged,    // the therapist set a guided exercise's guidance (value: percent)
    Brakes,             // value 1: the brakes went on in a hold's standstill; 0: released
};

struct SessionEvent {
    std::int64_t id = 0;
    double t = 0.0; // s of session time
    EventKind kind = EventKind::Event;
    AlarmPriority priority = AlarmPriority::None;
    SessionEventCode code = SessionEventCode::Unspecified;
    std::int64_t value = 0; // code-specific, see SessionEventCode
    std::string text;       // English, as recorded
    std::string user;       // empty for the worker's own events
    std::string createdAt;
};

// An alarm the therapist had to answer at once: the review's red markers, the report's count.
inline bool isHighAlarm(const SessionEvent& e) noexcept
{
    return e.kind == EventKind::Alarm && e.priority == AlarmPriority::High;
}

// The stable names (database, exports, the CLI's JSON).
const char* eventKindName(EventKind kind) noexcept;
const char* alarmPriorityName(AlarmPriority priority) noexcept;
const char* sessionEventCodeName(SessionEventCode code) noexcept;
std::optional<EventKind> eventKindFromName(std::string_view name) noexcept;
std::optional<AlarmPriority> alarmPriorityFromName(std::string_view name) noexcept;
std::optional<SessionEventCode> sessionEventCodeFromName(std::string_view name) noexcept;

} // namespace genu::clinical
