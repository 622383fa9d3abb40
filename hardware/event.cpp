#include "hardware/event.hpp"

namespace genu::hardware {

const char* eventCodeName(EventCode code) noexcept
{
    switch (code) {
    case EventCode::StageChanged: return "stage-changed";
    case EventCode::CommandReceived: return "command-received";
    case EventCode::RecordingBacklog: return "recording-backlog";
    case EventCode::RecordingRecovered: return "recording-recovered";
    case EventCode::RecordingLost: return "recording-lost";
    case EventCode::DeadlineFault: return "deadline-fault";
    case EventCode::RobotFault: return "robot-fault";
    case EventCode::SafetyLimit: return "safety-limit";
    }
    return "unknown";
}

const char* eventPriorityName(EventPriority priority) noexcept
{
    switch (priority) {
    case EventPriority::Low: return "low";
    case EventPriority::Medium: return "medium";
    case EventPriority::High: return "high";
    }
    return "unknown";
}

EventPriority defaultPriority(EventCode code) noexcept
{
    switch (code) {
    case EventCode::StageChanged:
    case EventCode::CommandReceived:
    case EventCode::RecordingRecovered: return EventPriority::Low;
    case EventCode::RecordingBacklog:
    case EventCode::SafetyLimit: return EventPriority::Medium;
    case EventCode::RecordingLost:
    case EventCode::DeadlineFault:
    case EventCode::RobotFault: return EventPriority::High;
    }
    return EventPriority::High;
}

} // namespace genu::hardware
