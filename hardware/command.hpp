#pragma once

// What the GUI asks of the worker, through the commands ring (GUI -> worker). Trivially copyable:
// it crosses threads by value.

#include <array>
#include <cstdint>
#include <type_traits>

namespace genu::hardware {

enum class CommandType : std::uint8_t {
    Start,  // begin the planned exercise
    Pause,  // hold where the robot is, with gravity compensation
    Resume, // continue after a pause or an acknowledged fault, re-planned from the measured pose
    Stop,   // decelerate along the path to rest, then hold
    EmergencyStop,   // controlled stop within one period budget, then hold
    SetGains,        // new Kp, Kd (reached gradually by the controller)
    SwitchEstimator, // hand control to another configured estimator
    Acknowledge,   // acknowledge a fault or an emergency stop: latches whose cause has gone clear;
                   // never moves
    ResetEstimate, // the therapist's reset of the leg estimate to its prior (only while holding)
    SetGuidance,   // a guided exercise's guidance (0..1), reached without a bump
};

const char* commandTypeName(CommandType type) noexcept;

struct Command {
    CommandType type = CommandType::Stop;
    std::uint32_t sequence = 0; // set by the sender, echoed in the events that answer it
    std::array<double, 4> kp{}; // SetGains: Kp per actuator (N/m)
    std::array<double, 4> kd{}; // SetGains: Kd per actuator (N s/m)
    std::int32_t estimator = 0; // SwitchEstimator: index into the estimators the app configured
    double guidance = 1.0;      // SetGuidance: 0 (the patient leads alone) .. 1 (the path's timing)
};

static_assert(std::is_trivially_copyable_v<Command>);

} // namespace genu::hardware
