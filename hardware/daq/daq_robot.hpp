#pragma once

// The RobotIo backend of the real robot (robot-model.md, "Transmission, drives, sensing"): drive
// commands on analog outputs (PCI-1720, 12-bit, +/-5 V), encoders on counters (PCI-1784), brakes
// and the watchdog heartbeat on digital outputs. Everything is in device units inside: per
// actuator, q = home offset + encoder sign * count * (m/count), and the command is
// volts = force sign * tau / (N/V), saturated to the drive's voltage and quantized to the DAC.
// Safe state (after deactivate() and any fault): 0 V on every drive, brakes engaged.

#include "core/model/robot_description.hpp"
#include "hardware/daq/daq_configuration.hpp"
#include "hardware/clock.hpp"
#include "hardware/daq/daq_device.hpp"
#include "hardware/robot_io.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace genu::hardware {

class DaqRobot final : public RobotIo {
public:
    // The devices of the three roles may be one object (the same card). They must outlive this.
    DaqRobot(DaqConfiguration configuration, const std::array<model::Drive, 4>& drives,
        DaqDevice& analogOutput, DaqDevice& counter, DaqDevice& digitalOutput);
    ~DaqRobot() override;
    DaqRobot(const DaqRobot&) = delete;
    DaqRobot& operator=(const DaqRobot&) = delete;

    // Opens the devices, checks every channel, its range and the drive data, then goes to the safe
    // state and reads the counters once. Clears a latched fault. Throws RobotIoError naming the
    // device, subdevice and channel.
    void configure(double controlPeriodSeconds) override;
    // Zero force, then brakes released. Throws RobotIoError when not configured, faulted, or a
    // device write fails (the backend is then back in its safe state).
    void activate() override;
    void deactivate() noexcept override;

    // Thread: real-time (no alloc, no lock, no throw).
    RobotReading read() noexcept override;
    // Ignored unless active and healthy.
    // Thread: real-time (no alloc, no lock, no throw).
    void write(const model::ActuatorVector& tau) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void setHeartbeat(bool high) noexcept override;
    // Writes the brake outputs when the wish changes (the digital output is not rewritten every
    // tick). Ignored unless active and healthy. Thread: real-time (no alloc, no lock, no throw).
    void setBrakes(bool applied) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void onError() noexcept override;
    RobotFault fault() const noexcept override { return fault_; }

    bool active() const noexcept { return active_; }
    // The DAC code that the force tau_i (N) of actuator i becomes (saturated and rounded).
    std::uint32_t dacCode(Eigen::Index i, double tau) const noexcept;
    // The unwrapped encoder counts of the last read() (counts since the counter's zero).
    const std::array<std::int64_t, 4>& counts() const noexcept { return counts_; }
    // Writes 0 V to every drive; false when a write failed (the fault is then latched).
    // Thread: real-time (no alloc, no lock, no throw).
    bool writeZeroForce() noexcept;
    // The sign check of docs/daq.md: commands tau (N, scaled and saturated as write() does) while
    // the brakes hold the actuators. Does nothing and returns false unless configured, healthy and
    // not active (so the brakes are engaged); false also when a write failed (the fault is then
    // latched). Thread: real-time (no alloc, no lock, no throw).
    bool writeWithBrakesEngaged(const model::ActuatorVector& tau) noexcept;

private:
    bool writeForces(const model::ActuatorVector& tau) noexcept;
    bool writeBrakes(bool released) noexcept;
    void enterSafeState() noexcept;
    void latch(RobotFault fault) noexcept;

    DaqConfiguration configuration_;
    std::array<model::Drive, 4> drives_;
    DaqDevice& analogOutput_;
    DaqDevice& counter_;
    DaqDevice& digitalOutput_;

    std::array<std::uint32_t, 4> dacMaxdata_{};
    std::array<VoltageRange, 4> dacRange_{};
    std::array<std::uint64_t, 4> counterModulus_{}; // maxdata + 1: where a counter wraps
    std::array<std::uint32_t, 4> lastRaw_{};
    std::array<std::int64_t, 4> counts_{};
    model::ActuatorVector q_ = model::ActuatorVector::Zero();
    RealClock clock_;
    double sampleTime_ =
        -1.0; // s on CLOCK_MONOTONIC: when q_ was read, the middle of the counter reads
    RobotFault fault_ = RobotFault::None;
    bool configured_ = false;
    bool active_ = false;
    bool brakesCommanded_ = false; // setBrakes() while active; activate() releases them
};

} // namespace genu::hardware
