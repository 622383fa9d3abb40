#include "core/safety/safety_text.hpp"

#include "core/model/coordinates.hpp"
#include "core/trajectory/motion_profile.hpp"

#include <array>
#include <cstdio>

namespace genu::safety {

const char* safetyStateName(SafetyState state) noexcept
{
    switch (state) {
    case SafetyState::Idle:
        return "idle";
    case SafetyState::Transferring:
        return "transferring";
    case SafetyState::Running:
        return "running";
    case SafetyState::Pausing:
        return "pausing";
    case SafetyState::Paused:
        return "paused";
    case SafetyState::Stopping:
        return "stopping";
    case SafetyState::Stopped:
        return "stopped";
    case SafetyState::EmergencyStopping:
        return "emergency-stopping";
    case SafetyState::EmergencyStopped:
        return "emergency-stopped";
    case SafetyState::Fault:
        return "fault";
    case SafetyState::Completed:
        return "completed";
    case SafetyState::Held:
        return "held";
    }
    return "unknown";
}

const char* safetyFaultName(SafetyFault fault) noexcept
{
    switch (fault) {
    case SafetyFault::None:
        return "none";
    case SafetyFault::TrackingError:
        return "tracking-error";
    case SafetyFault::ActuatorSpeed:
        return "actuator-speed";
    case SafetyFault::Stroke:
        return "stroke";
    case SafetyFault::SphericalCone:
        return "spherical-cone";
    case SafetyFault::CentralUJoint:
        return "central-u-joint";
    case SafetyFault::Singularity:
        return "singularity";
    case SafetyFault::ForceSaturation:
        return "force-saturation";
    case SafetyFault::Stall:
        return "stall";
    case SafetyFault::PoseLost:
        return "pose-lost";
    case SafetyFault::EncoderFault:
        return "encoder-fault";
    case SafetyFault::DriveFault:
        return "drive-fault";
    case SafetyFault::CommandTimeout:
        return "command-timeout";
    case SafetyFault::DeviceError:
        return "device-error";
    case SafetyFault::EncoderFrozen:
        return "encoder-frozen";
    case SafetyFault::Corridor:
        return "corridor";
    }
    return "unknown";
}

const char* safetyCommandName(SafetyCommand command) noexcept
{
    switch (command) {
    case SafetyCommand::None:
        return "none";
    case SafetyCommand::Start:
        return "start";
    case SafetyCommand::Pause:
        return "pause";
    case SafetyCommand::Resume:
        return "resume";
    case SafetyCommand::Stop:
        return "stop";
    case SafetyCommand::EmergencyStop:
        return "emergency-stop";
    case SafetyCommand::Acknowledge:
        return "acknowledge";
    }
    return "unknown";
}

std::string describeSafetyEvent(const SafetyEvent& e)
{
    static constexpr std::array<const char*, model::kActuatorCount> kActuators{
        "q13", "q23", "q33", "q42"};
    auto number = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.4g", v);
        return std::string(text);
    };
    auto actuator = [&](int i) {
        return i >= 0 && i < model::kActuatorCount
            ? std::string(" on ") + kActuators[static_cast<std::size_t>(i)]
            : std::string();
    };
    switch (e.code) {
    case SafetyEventCode::StateChanged:
        return std::string("state ") + safetyStateName(e.state);
    case SafetyEventCode::Fault: {
        std::string text = std::string("fault ") + safetyFaultName(e.fault);
        switch (e.fault) {
        case SafetyFault::TrackingError:
        case SafetyFault::Stroke:
            return text + actuator(e.index) + ": " + number(e.value * 1e3) + " mm, limit " +
                number(e.limit * 1e3) + " mm";
        case SafetyFault::ActuatorSpeed:
            return text + actuator(e.index) + ": " + number(e.value * 1e3) + " mm/s > " +
                number(e.limit * 1e3) + " mm/s";
        case SafetyFault::ForceSaturation:
            return text + actuator(e.index) + ": " + number(e.value) + " N > " + number(e.limit) +
                " N";
        case SafetyFault::EncoderFrozen:
            if (e.limit < 1.0) { // the held-still rule: metres the others moved
                return text + actuator(e.index) +
                    ": the reading stood still while the others moved by " + number(e.value * 1e3) +
                    " mm > " + number(e.limit * 1e3) + " mm";
            }
            return text + actuator(e.index) +
                ": the reading stood still while the drive's push changed by " + number(e.value) +
                " N > " + number(e.limit) + " N";
        case SafetyFault::Corridor:
            return text + ": " + number(e.value * 1e3) + " mm across the path, limit " +
                number(e.limit * 1e3) + " mm";
        case SafetyFault::SphericalCone:
            return text + " of limb " + std::to_string(e.index + 1) + ": " +
                number(e.value / trajectory::kDegree) + " deg > " +
                number(e.limit / trajectory::kDegree) + " deg";
        case SafetyFault::CentralUJoint:
            return text + ": " + number(e.value / trajectory::kDegree) + " deg, limit " +
                number(e.limit / trajectory::kDegree) + " deg";
        case SafetyFault::Singularity:
            return e.index < 0 ? text + ": |det J| " + number(e.value) + " < " + number(e.limit)
                               : text + ": OTS angle " + number(e.value / trajectory::kDegree) +
                    " deg < " + number(e.limit / trajectory::kDegree) + " deg";
        case SafetyFault::Stall:
            return text + ": the loop did not run for " + number(e.value * 1e3) +
                " ms, tolerable " + number(e.limit * 1e3) + " ms";
        default:
            return text;
        }
    }
    case SafetyEventCode::DrivesDisabled:
        return std::string("drives disabled after ") + safetyFaultName(e.fault) +
            ": the leg rests on the brakes";
    case SafetyEventCode::StallTolerated:
        return "the loop did not run for " + number(e.value * 1e3) + " ms (tolerable " +
            number(e.limit * 1e3) + " ms): the exercise goes on";
    case SafetyEventCode::Acknowledged:
        return std::string("acknowledged ") +
            (e.fault == SafetyFault::None ? "emergency stop" : safetyFaultName(e.fault)) +
            ": holding; resume re-plans from here";
    case SafetyEventCode::Brakes:
        return e.value > 0.5 ? "brakes on: the held platform stands still on them"
                             : "brakes released";
    case SafetyEventCode::LimitWarning:
        return "close to a stroke or singularity limit";
    case SafetyEventCode::CommandRejected:
        return std::string("command ") + safetyCommandName(e.command) + " refused in state " +
            safetyStateName(e.state);
    case SafetyEventCode::StageChanged:
        return "stage " + std::to_string(e.index);
    }
    return "unknown event";
}

} // namespace genu::safety
