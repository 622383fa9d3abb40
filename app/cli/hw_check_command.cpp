// genu-cli hw check: opens the DAQ cards, reads the encoders and holds zero force (or, for the sign
// check, a small --force) with the brakes engaged for a while, then leaves the drives at 0 V
// (docs/daq.md, the first checks on the robot).
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/cli/robot_option.hpp"
#include "app/common/data_locations.hpp"
#include "core/json/json_writer.hpp"
#include "hardware/clock.hpp"
#include "hardware/daq/daq_rig.hpp"

#include <cmath>
#include <iostream>

namespace genu::cli {

namespace {

constexpr double kPeriodSeconds = 0.01; // the robot's control period (robot-model.md)
constexpr double kSignCheckVolts = 1.0; // the largest --force command, in drive volts

void writeCounts(json::JsonWriter& w, const std::array<std::int64_t, 4>& counts)
{
    w.beginArray();
    for (const std::int64_t count : counts) {
        w.value(static_cast<long long>(count));
    }
    w.endArray();
}

int runHwCheck(const Arguments& arguments)
{
    const double seconds = arguments.number("seconds", 1.0);
    if (!(seconds > 0.0) || seconds > 3600.0) {
        throw badInput("option --seconds: expected a duration above 0 and at most 3600 s");
    }
    const std::string configurationPath =
        arguments.valueOr("config", app::shippedResource(app::kShippedDaqConfiguration).string());
    hardware::DaqConfiguration configuration;
    try {
        configuration = hardware::readDaqConfiguration(configurationPath);
    } catch (const hardware::RobotIoError& error) {
        throw badInput(error.what());
    }
    const model::RobotDescription robot = loadRobotOption(arguments);
    // The sign check of docs/daq.md: a small force the brakes certainly hold.
    model::ActuatorVector force = model::ActuatorVector::Zero();
    if (const auto values = arguments.numbers("force", 4)) {
        force = model::ActuatorVector(values->data());
    }
    model::ActuatorVector volts;
    for (Eigen::Index i = 0; i < 4; ++i) {
        const auto a = static_cast<std::size_t>(i);
        volts[i] = configuration.actuators[a].forceSign * force[i] / robot.drives[a].forcePerVolt;
        if (!(std::abs(volts[i]) <= kSignCheckVolts)) {
            throw badInput("option --force: item " + std::to_string(i + 1) + " needs " +
                std::to_string(volts[i]) + " V; the sign check allows at most 1 V per drive");
        }
    }

    hardware::DaqRig rig(configuration, robot.drives);
    hardware::DaqRobot& daq = rig.robot();
    try {
        daq.configure(kPeriodSeconds);
    } catch (const hardware::RobotIoError& error) {
        throw CliError(
            ExitCode::ComputationFailed, std::string("no usable DAQ card: ") + error.what());
    }

    const model::ActuatorVector qStart = daq.read().q;
    const std::array<std::int64_t, 4> countsStart = daq.counts();
    const auto ticks = static_cast<long long>(std::ceil(seconds / kPeriodSeconds));
    hardware::RealClock clock;
    const std::int64_t periodNs = static_cast<std::int64_t>(kPeriodSeconds * 1e9);
    std::int64_t deadline = clock.nowNs();
    hardware::RobotReading reading;
    long long tick = 0;
    for (; tick < ticks; ++tick) {
        reading = daq.read();
        daq.writeWithBrakesEngaged(force);
        daq.setHeartbeat(tick % 2 == 0);
        if (daq.fault() != hardware::RobotFault::None) {
            break;
        }
        deadline += periodNs;
        clock.sleepUntilNs(deadline);
    }
    daq.deactivate();
    if (daq.fault() != hardware::RobotFault::None) {
        throw CliError(ExitCode::ComputationFailed,
            "the DAQ device failed at tick " + std::to_string(tick) +
                "; the drives were sent 0 V and the brakes stay engaged");
    }

    json::JsonWriter w;
    w.beginObject();
    w.key("devices").beginObject();
    w.key("analog_output").value(configuration.analogOutput.device);
    w.key("counter").value(configuration.counter.device);
    w.key("digital_output").value(configuration.digitalOutput.device);
    w.endObject();
    w.key("seconds").value(seconds);
    w.key("ticks").value(tick);
    w.key("brakes").value("engaged");
    w.key("force").vector(force);
    w.key("command_volts").vector(volts);
    w.key("q_ind_start").vector(qStart);
    w.key("counts_start");
    writeCounts(w, countsStart);
    w.key("q_ind").vector(reading.q);
    w.key("counts");
    writeCounts(w, daq.counts());
    w.endObject();
    std::cout << w.str() << "\n";
    return 0;
}

} // namespace

Command hwCheckCommand()
{
    return {{"hw check",
                "open the DAQ cards, read the encoders and command zero force with the brakes "
                "engaged (JSON)",
                {{"config", "FILE",
                     "DAQ wiring, signs and offsets (default " +
                         app::shippedResource(app::kShippedDaqConfiguration).string() + ")"},
                    robotOptionSpec(), {"seconds", "S", "how long to hold the command (default 1)"},
                    {"force", "f13,f23,f33,f42",
                        "sign check: forces (N, at most 1 V per drive) held against the engaged "
                        "brakes (default 0)"}}},
        runHwCheck};
}

} // namespace genu::cli
