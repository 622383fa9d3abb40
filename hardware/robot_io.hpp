#pragma once

// The boundary between the worker and a robot (architecture.md, "Layers"; the lifecycle follows
// ros2_control's hardware interfaces): configure, activate, read, write, deactivate, on error.
// SI units cross it (metres, newtons); counts, volts and channel numbers stay inside the backend.

#include "core/model/coordinates.hpp"

#include <cstdint>
#include <stdexcept>

namespace genu::hardware {

// Why a backend cannot go on. Latched by the backend until it is configured again.
enum class RobotFault : std::uint8_t {
    None,
    EncoderFault,   // a counter froze, jumped or stopped answering
    DriveFault,     // a drive reported an error or lost its enable
    CommandTimeout, // no write() arrived within the backend's timeout
    DeviceError,    // the card or its driver failed
};

enum class RobotStatus : std::uint8_t {
    Ok,
    Inactive,  // not activated (or deactivated): q is the last known value, forces are not applied
    Faulted,   // see RobotReading::fault; the backend has gone to its safe state
    EndOfData, // a replay has no rows left: q holds the last row
};

// What read() returns each tick.
struct RobotReading {
    model::ActuatorVector q =
        model::ActuatorVector::Zero(); // measured q_ind = (q13, q23, q33, q42) (m)
    // When the backend sampled q (s), on the backend's own monotonic time base: only differences
    // mean anything. Velocities are differences of stamped positions, so that a tick that starts
    // late or early does not divide one interval's motion by another interval's length. Negative:
    // not stamped (the reader falls back to its tick times).
    double sampleTime = -1.0;
    RobotStatus status = RobotStatus::Inactive;
    RobotFault fault = RobotFault::None;
};

// Thrown by configure() and activate() when a backend cannot be brought up (bad channel map,
// missing device, data that do not fit the period).
class RobotIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class RobotIo {
public:
    virtual ~RobotIo() = default;

    // Prepares everything the real-time path needs for ticks of controlPeriodSeconds: opens the
    // device, checks the mapping, preallocates. May allocate; throws RobotIoError.
    virtual void configure(double controlPeriodSeconds) = 0;
    // Releases the brakes and enables the drives with zero force. Throws RobotIoError.
    virtual void activate() = 0;
    // Zero force, drives disabled, brakes applied. Safe to call in any state.
    virtual void deactivate() noexcept = 0;

    // The encoders, converted to metres.
    // Thread: real-time (no alloc, no lock, no throw).
    virtual RobotReading read() noexcept = 0;
    // Commanded actuator forces tau (N), converted and saturated to the drives' range by the
    // backend. Thread: real-time (no alloc, no lock, no throw).
    virtual void write(const model::ActuatorVector& tau) noexcept = 0;
    // The digital output an external watchdog monitors: the worker toggles it every tick so that
    // drive power is removed when the loop stops (architecture.md, "Safety semantics").
    // Thread: real-time (no alloc, no lock, no throw).
    virtual void setHeartbeat(bool high) noexcept = 0;
    // The brakes while active: applied holds the actuators where they are (the supervisor's
    // standstill in a hold; the drives stay enabled and keep their force), released lets them
    // move. activate() releases them; deactivate() and onError() apply them whatever this says.
    // Thread: real-time (no alloc, no lock, no throw).
    virtual void setBrakes(bool applied) noexcept = 0;
    // Called by the worker once when read() first reports a fault: the backend commands zero force
    // and disables its drives, without waiting for deactivate().
    // Thread: real-time (no alloc, no lock, no throw).
    virtual void onError() noexcept = 0;
    // The latched fault, None when healthy.
    virtual RobotFault fault() const noexcept = 0;
};

} // namespace genu::hardware
