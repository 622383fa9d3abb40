#pragma once

// A RobotIo backend that plays recorded encoder data: rows of q_ind at a fixed period (for example
// the lab's trrK_qinde.txt at 100 Hz). Commands move nothing; the last force and heartbeat are
// kept, and every written force is logged up to a capacity fixed at configure(), for tests and dry
// runs of a controller against a recorded motion.

#include "hardware/robot_io.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace genu::hardware {

// Whitespace-separated rows of four actuator lengths q13 q23 q33 q42 (m); blank lines and lines
// starting with '#' are skipped. Throws RobotIoError naming file:line:column on bad input.
std::vector<model::ActuatorVector> readEncoderRecording(const std::string& path);

class ReplayRobot final : public RobotIo {
public:
    // rows[k] was measured at k * recordedPeriodSeconds.
    ReplayRobot(std::vector<model::ActuatorVector> rows, double recordedPeriodSeconds,
        std::size_t commandLogCapacity = 0);

    // Throws RobotIoError when there are no rows or a period is not positive.
    void configure(double controlPeriodSeconds) override;
    void activate() override;
    void deactivate() noexcept override;

    // Read k (from 0) returns the last row measured at or before k * controlPeriod (an encoder
    // holds its count between samples); after the last row, that row with RobotStatus::EndOfData.
    // Thread: real-time (no alloc, no lock, no throw).
    RobotReading read() noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void write(const model::ActuatorVector& tau) noexcept override;
    // Thread: real-time (no alloc, no lock, no throw).
    void setHeartbeat(bool high) noexcept override;
    // A replay has no brakes: what the loop asked for is kept for tests.
    // Thread: real-time (no alloc, no lock, no throw).
    void setBrakes(bool applied) noexcept override { brakesCommanded_ = applied; }
    bool brakesCommanded() const noexcept { return brakesCommanded_; }
    // Thread: real-time (no alloc, no lock, no throw).
    void onError() noexcept override;
    RobotFault fault() const noexcept override { return RobotFault::None; }

    bool active() const noexcept { return active_; }
    std::size_t rowCount() const noexcept { return rows_.size(); }
    std::uint64_t reads() const noexcept { return reads_; }
    std::uint64_t writes() const noexcept { return writes_; }
    std::uint64_t heartbeatToggles() const noexcept { return heartbeatToggles_; }
    std::uint64_t errors() const noexcept { return errors_; }
    const model::ActuatorVector& lastForce() const noexcept { return lastForce_; }
    // The first commandLogCapacity forces written since configure(), in order.
    const std::vector<model::ActuatorVector>& forceLog() const noexcept { return forceLog_; }

private:
    std::vector<model::ActuatorVector> rows_;
    double recordedPeriodSeconds_;
    double controlPeriodSeconds_ = 0.0;
    std::size_t commandLogCapacity_;
    std::vector<model::ActuatorVector> forceLog_;
    model::ActuatorVector lastForce_ = model::ActuatorVector::Zero();
    bool brakesCommanded_ = false;
    std::uint64_t reads_ = 0;
    std::uint64_t writes_ = 0;
    std::uint64_t heartbeatToggles_ = 0;
    std::uint64_t errors_ = 0;
    bool heartbeat_ = false;
    bool configured_ = false;
    bool active_ = false;
};

} // namespace genu::hardware
