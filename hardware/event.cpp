#include "hardware/event.hpp"

namespace genu::hardware {

const char* eventCodeName(EventCode code) noexcept
{
    switch (code) {
    case EventCode::StageChanged:
        return "stage-changed";
    case EventCode::CommandReceived:
        return "command-received";
    case EventCode::RecordingBacklog:
        return "recording-backlog";
    case EventCode::RecordingRecovered:
        return "recording-recovered";
    case EventCode::RecordingLost:
        return "recording-lost";
    case EventCode::RobotFault:
        return "robot-fault";
    case EventCode::DrivesDisabled:
        return "drives-disabled";
    case EventCode::SafetyLimit:
        return "safety-limit";
    case EventCode::LoopStall:
        return "loop-stall";
    case EventCode::Acknowledged:
        return "acknowledged";
    case EventCode::CommandRefused:
        return "command-refused";
    case EventCode::EstimateReset:
        return "estimate-reset";
    case EventCode::GuidanceChanged:
        return "guidance-changed";
    case EventCode::Brakes:
        return "brakes";
    }
    return "unknown";
}

EventPriority defaultPriority(EventCode code) noexcept
{
    switch (code) {
    case EventCode::StageChanged:
    case EventCode::CommandReceived:
    case EventCode::RecordingRecovered:
    case EventCode::Acknowledged:
    case EventCode::CommandRefused:
    case EventCode::EstimateReset:
    case EventCode::GuidanceChanged:
    case EventCode::Brakes:
        return EventPriority::Low;
    case EventCode::RecordingBacklog:
    case EventCode::LoopStall:
    case EventCode::SafetyLimit:
        return EventPriority::Medium;
    case EventCode::RecordingLost:
    case EventCode::RobotFault:
        return EventPriority::High;
    case EventCode::DrivesDisabled:
        return EventPriority::High;
    }
    return EventPriority::High;
}

} // namespace genu::hardware
