#pragma once

// What the safety supervisor (core/safety/safety_supervisor.hpp) is in, is told, finds and says:
// its states, the therapist's commands, the faults it latches and the events it raises, as plain
// values the real-time path copies through the rings.

#include <cstdint>

namespace genu::safety {

enum class SafetyState : std::uint8_t {
    Idle,         // no exercise: holding where the robot was found
    Transferring, // re-planning: a smooth move from the measured pose to the path (start, resume,
                  // recovery)
    Running,      // following the path
    Pausing,      // decelerating along the path to a pause
    Paused,       // holding on the path; resume continues
    Stopping,     // decelerating along the path to a stop
    Stopped,      // holding after a stop; start runs the exercise again from its start
    EmergencyStopping, // decelerating fast along the path
    EmergencyStopped,  // holding after an emergency stop; acknowledge it to go on
    Fault,             // a latched fault: the supervisor's own hold, or the drives disabled
    Completed,         // the path ended: holding its end pose
    Held // an acknowledged fault or emergency stop: holding where it stopped; resume re-plans
};

enum class SafetyCommand : std::uint8_t {
    None,
    Start,
    Pause,
    Resume,
    Stop,
    EmergencyStop,
    Acknowledge
};

enum class SafetyFault : std::uint8_t {
    None,
    TrackingError,   // index: actuator; value |q - q_ref| (m)
    ActuatorSpeed,   // index: actuator; value |q_dot| (m/s)
    Stroke,          // index: actuator; value q (m)
    SphericalCone,   // index: limb; value the angle (rad)
    CentralUJoint,   // value theta + q41 (rad)
    Singularity,     // value |det J| (index -1) or the smallest OTS angle (index: the pair, rad)
    ForceSaturation, // index: actuator; value the commanded force (N)
    Stall,           // value: the loop's interruption (s), limit the tolerable one
    PoseLost,        // forward kinematics gave no pose
    EncoderFault,    // hardware: a counter froze, jumped or stopped answering
    DriveFault,      // hardware: a drive reported an error
    CommandTimeout,  // hardware: the backend received no command in time
    DeviceError,     // hardware: the card or its driver failed
    EncoderFrozen,   // index: actuator; value how much its push changed while its reading stood
                     // still (N), or (limit < 1) how far the others moved meanwhile (m)
    Corridor         // a guided exercise: value the distance across the path (m, actuator space)
};

// What the backend reports (mirrors the hardware layer's RobotFault without depending on it).
enum class HardwareFault : std::uint8_t { None, Encoder, Drive, CommandTimeout, Device };

enum class SafetyEventCode : std::uint8_t {
    StateChanged,    // state: the new state
    Fault,           // fault, index, value, limit
    DrivesDisabled,  // fault: the hardware fault; the leg rests on the brakes
    LimitWarning,    // close to a stroke or singularity limit (once per approach)
    CommandRejected, // command: not allowed in this state (or the hardware is still faulted)
    StageChanged,    // index: the new stage
    StallTolerated,  // value: the loop's interruption (s), limit the tolerable one: the exercise
                     // goes on
    Acknowledged,    // fault: what was acknowledged (None for an emergency stop); now Held
    Brakes           // value: 1 the brakes went on (a standstill in a hold), 0 released
};

struct SafetyEvent {
    SafetyEventCode code = SafetyEventCode::StateChanged;
    SafetyState state = SafetyState::Idle;
    SafetyFault fault = SafetyFault::None;
    SafetyCommand command = SafetyCommand::None;
    int index = -1;
    double value = 0.0;
    double limit = 0.0;
};

inline constexpr int kMaxSafetyEvents = 8;

// A fault the backend reported (the drives go off), as against one the supervisor found.
bool isHardwareFault(SafetyFault fault) noexcept;

} // namespace genu::safety
