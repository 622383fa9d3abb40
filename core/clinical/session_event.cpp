#include "core/clinical/session_event.hpp"

#include <array>
#include <utility>

namespace genu::clinical {

namespace {

constexpr std::array<std::pair<EventKind, const char*>, 4> kKinds{{
    {EventKind::Event, "event"},
    {EventKind::Alarm, "alarm"},
    {EventKind::Stage, "stage"},
    {EventKind::Annotation, "annotation"},
}};

constexpr std::array<std::pair<AlarmPriority, const char*>, 4> kPriorities{{
    {AlarmPriority::None, "none"},
    {AlarmPriority::Low, "low"},
    {AlarmPriority::Medium, "medium"},
    {AlarmPriority::High, "high"},
}};

constexpr std::array<std::pair<SessionEventCode, const char*>, 22> kCodes{{
    {SessionEventCode::Unspecified, "unspecified"},
    {SessionEventCode::SessionStarted, "session_started"},
    {SessionEventCode::Annotation, "annotation"},
    {SessionEventCode::Acknowledged, "acknowledged"},
    {SessionEventCode::Held, "held"},
    {SessionEventCode::Stage, "stage"},
    {SessionEventCode::Command, "command"},
    {SessionEventCode::CommandRefused, "command_refused"},
    {SessionEventCode::StateChanged, "state_changed"},
    {SessionEventCode::Repetition, "repetition"},
    {SessionEventCode::EstimateReset, "estimate_reset"},
    {SessionEventCode::RecordingBacklog, "recording_backlog"},
    {SessionEventCode::RecordingRecovered, "recording_recovered"},
    {SessionEventCode::RecordingLost, "recording_lost"},
    {SessionEventCode::RecorderAlarm, "recorder_alarm"},
    {SessionEventCode::RecorderRecovered, "recorder_recovered"},
    {SessionEventCode::LoopStall, "loop_stall"},
    {SessionEventCode::RobotFault, "robot_fault"},
    {SessionEventCode::SafetyLimit, "safety_limit"},
    {SessionEventCode::DrivesDisabled, "drives_disabled"},
    {SessionEventCode::GuidanceChanged, "guidance_changed"},
    {SessionEventCode::Brakes, "brakes"},
}};

template <typename Enum, std::size_t N>
const char* nameOf(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) noexcept
{
    for (const auto& [e, name] : table) {
        if (e == value) {
            return name;
        }
    }
    return table.front().second;
}

template <typename Enum, std::size_t N>
std::optional<Enum> fromName(
    const std::array<std::pair<Enum, const char*>, N>& table, std::string_view name) noexcept
{
    for (const auto& [e, n] : table) {
        if (name == n) {
            return e;
        }
    }
    return std::nullopt;
}

} // namespace

const char* eventKindName(EventKind kind) noexcept { return nameOf(kKinds, kind); }
const char* alarmPriorityName(AlarmPriority priority) noexcept
{
    return nameOf(kPriorities, priority);
}
const char* sessionEventCodeName(SessionEventCode code) noexcept { return nameOf(kCodes, code); }

std::optional<EventKind> eventKindFromName(std::string_view name) noexcept
{
    return fromName(kKinds, name);
}
std::optional<AlarmPriority> alarmPriorityFromName(std::string_view name) noexcept
{
    return fromName(kPriorities, name);
}
std::optional<SessionEventCode> sessionEventCodeFromName(std::string_view name) noexcept
{
    return fromName(kCodes, name);
}

} // namespace genu::clinical
