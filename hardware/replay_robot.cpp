#include "hardware/replay_robot.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <utility>

namespace genu::hardware {

namespace {

[[noreturn]] void fail(
    const std::string& path, std::size_t line, std::size_t column, const std::string& what)
{
    throw RobotIoError(
        path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
}

} // namespace

std::vector<model::ActuatorVector> readEncoderRecording(const std::string& path)
{
    std::ifstream file(path);
    if (!file) {
        throw RobotIoError(path + ": cannot open the encoder recording");
    }
    std::vector<model::ActuatorVector> rows;
    std::string text;
    std::size_t lineNumber = 0;
    while (std::getline(file, text)) {
        ++lineNumber;
        const std::size_t first = text.find_first_not_of(" \t\r");
        if (first == std::string::npos || text[first] == '#') {
            continue;
        }
        model::ActuatorVector q;
        const char* cursor = text.c_str();
        for (Eigen::Index i = 0; i < 4; ++i) {
            while (*cursor == ' ' || *cursor == '\t') {
                ++cursor;
            }
            const auto column = static_cast<std::size_t>(cursor - text.c_str()) + 1;
            if (*cursor == '\0' || *cursor == '\r') {
                fail(path, lineNumber, column,
                    "expected 4 values (q13 q23 q33 q42, m), found " + std::to_string(i));
            }
            char* end = nullptr;
            errno = 0;
            const double value = std::strtod(cursor, &end);
            if (end == cursor || (*end != ' ' && *end != '\t' && *end != '\r' && *end != '\0') ||
                errno == ERANGE || !std::isfinite(value)) {
                fail(path, lineNumber, column, "not a finite number");
            }
            q[i] = value;
            cursor = end;
        }
        while (*cursor == ' ' || *cursor == '\t' || *cursor == '\r') {
            ++cursor;
        }
        if (*cursor != '\0') {
            fail(path, lineNumber, static_cast<std::size_t>(cursor - text.c_str()) + 1,
                "more than 4 values in a row");
        }
        rows.push_back(q);
    }
    return rows;
}

ReplayRobot::ReplayRobot(std::vector<model::ActuatorVector> rows, double recordedPeriodSeconds,
    std::size_t commandLogCapacity)
    : rows_(std::move(rows)), recordedPeriodSeconds_(recordedPeriodSeconds),
      commandLogCapacity_(commandLogCapacity)
{
}

void ReplayRobot::configure(double controlPeriodSeconds)
{
    if (rows_.empty()) {
        throw RobotIoError("replay: the recording has no rows");
    }
    if (!(recordedPeriodSeconds_ > 0.0) || !(controlPeriodSeconds > 0.0)) {
        throw RobotIoError("replay: the recorded and control periods must be positive");
    }
    controlPeriodSeconds_ = controlPeriodSeconds;
    forceLog_.clear();
    forceLog_.reserve(commandLogCapacity_);
    lastForce_.setZero();
    reads_ = writes_ = heartbeatToggles_ = errors_ = 0;
    configured_ = true;
    active_ = false;
}

void ReplayRobot::activate()
{
    if (!configured_) {
        throw RobotIoError("replay: activate() before configure()");
    }
    active_ = true;
}

void ReplayRobot::deactivate() noexcept
{
    active_ = false;
    lastForce_.setZero();
}

RobotReading ReplayRobot::read() noexcept
{
    RobotReading reading;
    if (!configured_) {
        return reading;
    }
    // The small tolerance keeps k * T_control / T_recorded = 3 from landing on 2.9999999.
    const double position =
        static_cast<double>(reads_) * controlPeriodSeconds_ / recordedPeriodSeconds_;
    const auto row = static_cast<std::size_t>(std::floor(position + 1e-9));
    ++reads_;
    // Stamped with the row's recorded time: a row read twice (recorded slower than the control
    // rate) is one sample, not a standstill followed by a jump.
    if (row >= rows_.size()) {
        reading.q = rows_.back();
        reading.sampleTime = static_cast<double>(rows_.size() - 1) * recordedPeriodSeconds_;
        reading.status = RobotStatus::EndOfData;
        return reading;
    }
    reading.q = rows_[row];
    reading.sampleTime = static_cast<double>(row) * recordedPeriodSeconds_;
    reading.status = active_ ? RobotStatus::Ok : RobotStatus::Inactive;
    return reading;
}

void ReplayRobot::write(const model::ActuatorVector& tau) noexcept
{
    if (!active_) {
        return;
    }
    ++writes_;
    lastForce_ = tau;
    // reserve()d in configure(): below the capacity push_back does not allocate.
    if (forceLog_.size() < commandLogCapacity_) {
        forceLog_.push_back(tau);
    }
}

void ReplayRobot::setHeartbeat(bool high) noexcept
{
    if (high != heartbeat_) {
        ++heartbeatToggles_;
    }
    heartbeat_ = high;
}

void ReplayRobot::onError() noexcept
{
    ++errors_;
    lastForce_.setZero();
}

} // namespace genu::hardware
