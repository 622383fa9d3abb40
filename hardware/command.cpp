#include "hardware/command.hpp"

namespace genu::hardware {

const char* commandTypeName(CommandType type) noexcept
{
    switch (type) {
    case CommandType::Start:
        return "start";
    case CommandType::Pause:
        return "pause";
    case CommandType::Resume:
        return "resume";
    case CommandType::Stop:
        return "stop";
    case CommandType::EmergencyStop:
        return "emergency-stop";
    case CommandType::SetGains:
        return "set-gains";
    case CommandType::SwitchEstimator:
        return "switch-estimator";
    case CommandType::Acknowledge:
        return "acknowledge";
    case CommandType::ResetEstimate:
        return "reset-estimate";
    case CommandType::SetGuidance:
        return "set-guidance";
    }
    return "unknown";
}

} // namespace genu::hardware
