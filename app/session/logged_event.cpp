#include "app/session/logged_event.hpp"

#include "app/session/event_text.hpp"
#include "core/safety/safety_supervisor.hpp"
#include "hardware/command.hpp"

namespace genu::session {

using safety::SafetyState;

namespace {

clinical::AlarmPriority alarmPriority(hardware::EventPriority priority)
{
    switch (priority) {
    case hardware::EventPriority::Low:
        return clinical::AlarmPriority::Low;
    case hardware::EventPriority::Medium:
        return clinical::AlarmPriority::Medium;
    case hardware::EventPriority::High:
        return clinical::AlarmPriority::High;
    }
    return clinical::AlarmPriority::High;
}

} // namespace

LoggedEvent loggedWorkerEvent(const hardware::Event& event, trajectory::ProtocolType type)
{
    LoggedEvent e;
    e.t = event.t;
    e.tick = event.tick;
    e.value = event.value;
    // A worker event is an alarm of its priority unless it says what happened and no more.
    e.kind = clinical::EventKind::Alarm;
    e.priority = alarmPriority(event.priority);
    const auto notice = [&e](clinical::SessionEventCode code) {
        e.kind = clinical::EventKind::Event;
        e.priority = clinical::AlarmPriority::None;
        e.code = code;
    };
    switch (event.code) {
    case hardware::EventCode::StageChanged:
        notice(clinical::SessionEventCode::Stage);
        e.kind = clinical::EventKind::Stage;
        e.stageName = stageName(type, static_cast<int>(event.value));
        e.text = "stage " + std::to_string(event.value) + ": " + e.stageName;
        break;
    case hardware::EventCode::CommandReceived:
        notice(clinical::SessionEventCode::Command);
        e.text = std::string("the worker received ") +
            hardware::commandTypeName(static_cast<hardware::CommandType>(event.value)) +
            (event.sequence == 0 ? std::string(" (the session's set duration is over)")
                                 : " (#" + std::to_string(event.sequence) + ")");
        break;
    case hardware::EventCode::RecordingBacklog:
        e.code = clinical::SessionEventCode::RecordingBacklog;
        e.text = "recording backlog: the exercise holds until the recorder catches up";
        break;
    case hardware::EventCode::RecordingRecovered:
        notice(clinical::SessionEventCode::RecordingRecovered);
        e.text = "the recorder caught up";
        break;
    case hardware::EventCode::RecordingLost:
        e.code = clinical::SessionEventCode::RecordingLost;
        e.text = "samples could not be recorded (" + std::to_string(event.value) + " so far)";
        break;
    case hardware::EventCode::LoopStall:
        e.code = clinical::SessionEventCode::LoopStall;
        e.text = "the control loop did not run for " +
            decimal(static_cast<double>(event.value) * 1e-3, 0) + " ms" +
            (event.priority == hardware::EventPriority::High ? "; the supervisor holds the robot"
                                                             : "; the exercise goes on");
        break;
    case hardware::EventCode::Acknowledged:
        notice(clinical::SessionEventCode::Held);
        e.text = "acknowledged: holding where the robot stopped; resume re-plans from here, or "
                 "end the session";
        break;
    case hardware::EventCode::CommandRefused: {
        notice(clinical::SessionEventCode::CommandRefused);
        const auto refused = static_cast<hardware::CommandType>(event.value & 0xff);
        const auto state = static_cast<SafetyState>((event.value >> 8) & 0xff);
        e.text = std::string(hardware::commandTypeName(refused)) + " refused while " +
            stateText(state) +
            (state == SafetyState::Fault || state == SafetyState::EmergencyStopped
                    ? ": acknowledge the alarm first"
                    : "");
        break;
    }
    case hardware::EventCode::EstimateReset:
        notice(clinical::SessionEventCode::EstimateReset);
        e.text = "the leg-mass estimate was reset to its prior by the therapist";
        break;
    case hardware::EventCode::GuidanceChanged:
        notice(clinical::SessionEventCode::GuidanceChanged);
        e.text = "guidance set to " + std::to_string(event.value) + " %";
        break;
    case hardware::EventCode::Brakes:
        notice(clinical::SessionEventCode::Brakes);
        e.text =
            event.value != 0 ? "brakes on: the held leg stands still on them" : "brakes released";
        break;
    case hardware::EventCode::RobotFault:
        e.code = clinical::SessionEventCode::RobotFault;
        e.text = "the robot backend reported a fault (" + std::to_string(event.value) + ")";
        break;
    case hardware::EventCode::DrivesDisabled:
        e.code = clinical::SessionEventCode::DrivesDisabled;
        e.text = std::string("drives off, brakes on after ") +
            safety::safetyFaultName(static_cast<safety::SafetyFault>(event.value)) +
            ": the leg rests on the brakes; end the session";
        break;
    case hardware::EventCode::SafetyLimit:
        e.code = clinical::SessionEventCode::SafetyLimit;
        e.text = std::string("safety limit: ") +
            safety::safetyFaultName(static_cast<safety::SafetyFault>(event.value)) +
            (static_cast<safety::SafetyFault>(event.value) == safety::SafetyFault::EncoderFrozen
                    ? "; the drives go off"
                    : "; the supervisor holds the robot");
        break;
    }
    return e;
}

} // namespace genu::session
