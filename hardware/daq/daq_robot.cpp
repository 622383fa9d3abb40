#include "hardware/daq/daq_robot.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace genu::hardware {

namespace {

constexpr const char* kActuatorNames[4] = {"q13", "q23", "q33", "q42"};

// A counter value as a signed count: the upper half of the counter's range is negative (a
// counter zeroed at home and moved backwards reads maxdata, maxdata - 1, ...).
std::int64_t signedCount(std::uint32_t raw, std::uint64_t modulus) noexcept
{
    const auto value = static_cast<std::int64_t>(raw);
    return static_cast<std::uint64_t>(raw) >= modulus / 2
        ? value - static_cast<std::int64_t>(modulus)
        : value;
}

} // namespace

DaqRobot::DaqRobot(DaqConfiguration configuration, const std::array<model::Drive, 4>& drives,
    DaqDevice& analogOutput, DaqDevice& counter, DaqDevice& digitalOutput)
    : configuration_(std::move(configuration)), drives_(drives), analogOutput_(analogOutput),
      counter_(counter), digitalOutput_(digitalOutput)
{
}

DaqRobot::~DaqRobot()
{
    if (configured_) {
        deactivate();
    }
}

void DaqRobot::configure(double controlPeriodSeconds)
{
    configured_ = false;
    active_ = false;
    if (!(controlPeriodSeconds > 0.0)) {
        throw RobotIoError("daq: the control period must be positive");
    }
    for (std::size_t i = 0; i < 4; ++i) {
        const model::Drive& d = drives_[i];
        if (!(d.forcePerVolt > 0.0) || !(d.metresPerCount > 0.0) || !(d.saturationVolts > 0.0)) {
            throw RobotIoError(std::string("daq: drive ") + kActuatorNames[i] +
                ": force per volt, metres per count and saturation voltage must be positive");
        }
    }
    analogOutput_.open();
    counter_.open();
    digitalOutput_.open();

    const DaqConfiguration& c = configuration_;
    for (std::size_t i = 0; i < 4; ++i) {
        const DaqActuatorChannels& ch = c.actuators[i];
        dacMaxdata_[i] = analogOutput_.maxdata(
            DaqSubdeviceKind::AnalogOutput, c.analogOutput.subdevice, ch.analogOutputChannel);
        dacRange_[i] = analogOutput_.analogOutputRange(
            c.analogOutput.subdevice, ch.analogOutputChannel, c.analogOutputRange);
        const double saturation = drives_[i].saturationVolts;
        if (!(dacRange_[i].minVolts <= -saturation && dacRange_[i].maxVolts >= saturation)) {
            throw RobotIoError(analogOutput_.path() + ": subdevice " +
                std::to_string(c.analogOutput.subdevice) + " channel " +
                std::to_string(ch.analogOutputChannel) + " range " +
                std::to_string(c.analogOutputRange) + " (" + std::to_string(dacRange_[i].minVolts) +
                " to " + std::to_string(dacRange_[i].maxVolts) +
                " V) does not cover the drive's +/-" + std::to_string(saturation) + " V of " +
                kActuatorNames[i]);
        }
        counterModulus_[i] = static_cast<std::uint64_t>(counter_.maxdata(DaqSubdeviceKind::Counter,
                                 c.counter.subdevice, ch.counterChannel)) +
            1;
    }
    for (const unsigned channel : c.brakeChannels) {
        digitalOutput_.configureDigitalOutput(c.digitalOutput.subdevice, channel);
    }
    digitalOutput_.configureDigitalOutput(c.digitalOutput.subdevice, c.heartbeatChannel);

    fault_ = RobotFault::None;
    configured_ = true;
    if (!writeZeroForce() || !writeBrakes(false)) {
        configured_ = false;
        throw RobotIoError(
            analogOutput_.path() + ": cannot bring the drives to 0 V with the brakes engaged");
    }
    for (std::size_t i = 0; i < 4; ++i) {
        std::uint32_t raw = 0;
        if (!counter_.counterRead(c.counter.subdevice, c.actuators[i].counterChannel, raw)) {
            configured_ = false;
            throw RobotIoError(counter_.path() + ": subdevice " +
                std::to_string(c.counter.subdevice) + " channel " +
                std::to_string(c.actuators[i].counterChannel) + ": cannot read the counter of " +
                kActuatorNames[i]);
        }
        lastRaw_[i] = raw;
        counts_[i] = signedCount(raw, counterModulus_[i]);
        const auto k = static_cast<Eigen::Index>(i);
        q_[k] = c.actuators[i].homeOffsetMetres +
            c.actuators[i].encoderSign * static_cast<double>(counts_[i]) *
                drives_[i].metresPerCount;
    }
}

void DaqRobot::activate()
{
    if (!configured_) {
        throw RobotIoError("daq: activate() before configure()");
    }
    if (fault_ != RobotFault::None) {
        throw RobotIoError("daq: activate() with a latched fault; configure() again");
    }
    if (!writeZeroForce() || !writeBrakes(true)) {
        latch(RobotFault::DeviceError);
        throw RobotIoError(digitalOutput_.path() + ": cannot release the brakes with zero force");
    }
    active_ = true;
    brakesCommanded_ = false;
}

void DaqRobot::deactivate() noexcept
{
    active_ = false;
    if (configured_) {
        writeZeroForce();
        writeBrakes(false);
    }
}

RobotReading DaqRobot::read() noexcept
{
    RobotReading reading;
    reading.q = q_;
    if (!configured_) {
        return reading;
    }
    if (fault_ == RobotFault::None) {
        const std::int64_t beforeNs = clock_.nowNs();
        for (std::size_t i = 0; i < 4; ++i) {
            const DaqActuatorChannels& ch = configuration_.actuators[i];
            std::uint32_t raw = 0;
            if (!counter_.counterRead(configuration_.counter.subdevice, ch.counterChannel, raw)) {
                latch(RobotFault::DeviceError);
                break;
            }
            // The step since the last read, taken the short way round the counter's range, so that
            // a counter narrower than 64 bits may wrap any number of times.
            const std::uint64_t modulus = counterModulus_[i];
            const std::uint64_t forward =
                (static_cast<std::uint64_t>(raw) + modulus - lastRaw_[i]) % modulus;
            const auto step = static_cast<std::int64_t>(forward);
            counts_[i] += forward >= modulus / 2 ? step - static_cast<std::int64_t>(modulus) : step;
            lastRaw_[i] = raw;
            const auto k = static_cast<Eigen::Index>(i);
            q_[k] = ch.homeOffsetMetres +
                ch.encoderSign * static_cast<double>(counts_[i]) * drives_[i].metresPerCount;
        }
        // A failed read keeps the previous stamp with the previous q.
        if (fault_ == RobotFault::None) {
            sampleTime_ = 0.5e-9 * static_cast<double>(beforeNs + clock_.nowNs());
        }
    }
    reading.q = q_;
    reading.sampleTime = sampleTime_;
    reading.fault = fault_;
    reading.status = fault_ != RobotFault::None ? RobotStatus::Faulted
        : active_                               ? RobotStatus::Ok
                                                : RobotStatus::Inactive;
    return reading;
}

std::uint32_t DaqRobot::dacCode(Eigen::Index i, double tau) const noexcept
{
    const auto a = static_cast<std::size_t>(i);
    const double saturation = drives_[a].saturationVolts;
    const double volts =
        std::clamp(configuration_.actuators[a].forceSign * tau / drives_[a].forcePerVolt,
            -saturation, saturation);
    const VoltageRange& range = dacRange_[a];
    const double maxdata = static_cast<double>(dacMaxdata_[a]);
    const double code =
        std::round((volts - range.minVolts) / (range.maxVolts - range.minVolts) * maxdata);
    // NaN forces (a broken controller) become 0 V rather than an undefined conversion.
    if (std::isnan(code)) {
        return dacCode(i, 0.0);
    }
    return static_cast<std::uint32_t>(std::clamp(code, 0.0, maxdata));
}

void DaqRobot::write(const model::ActuatorVector& tau) noexcept
{
    if (active_ && fault_ == RobotFault::None) {
        writeForces(tau);
    }
}

bool DaqRobot::writeWithBrakesEngaged(const model::ActuatorVector& tau) noexcept
{
    return configured_ && !active_ && fault_ == RobotFault::None && writeForces(tau);
}

bool DaqRobot::writeForces(const model::ActuatorVector& tau) noexcept
{
    for (Eigen::Index i = 0; i < 4; ++i) {
        const auto a = static_cast<std::size_t>(i);
        if (!analogOutput_.analogWrite(configuration_.analogOutput.subdevice,
                configuration_.actuators[a].analogOutputChannel, configuration_.analogOutputRange,
                dacCode(i, tau[i]))) {
            latch(RobotFault::DeviceError);
            return false;
        }
    }
    return true;
}

void DaqRobot::setHeartbeat(bool high) noexcept
{
    if (!configured_) {
        return;
    }
    if (!digitalOutput_.digitalWrite(
            configuration_.digitalOutput.subdevice, configuration_.heartbeatChannel, high)) {
        latch(RobotFault::DeviceError);
    }
}

void DaqRobot::setBrakes(bool applied) noexcept
{
    if (!active_ || fault_ != RobotFault::None || applied == brakesCommanded_) {
        return;
    }
    brakesCommanded_ = applied;
    if (!writeBrakes(!applied)) {
        latch(RobotFault::DeviceError);
    }
}

void DaqRobot::onError() noexcept { enterSafeState(); }

bool DaqRobot::writeZeroForce() noexcept
{
    if (!configured_) {
        return false;
    }
    bool ok = true;
    // Every channel is tried even after a failure: the others still go to 0 V.
    for (Eigen::Index i = 0; i < 4; ++i) {
        const auto a = static_cast<std::size_t>(i);
        ok = analogOutput_.analogWrite(configuration_.analogOutput.subdevice,
                 configuration_.actuators[a].analogOutputChannel, configuration_.analogOutputRange,
                 dacCode(i, 0.0)) &&
            ok;
    }
    if (!ok && fault_ == RobotFault::None) {
        fault_ = RobotFault::DeviceError;
        active_ = false;
        writeBrakes(false);
    }
    return ok;
}

bool DaqRobot::writeBrakes(bool released) noexcept
{
    const bool level =
        released ? configuration_.brakeReleaseLevel : !configuration_.brakeReleaseLevel;
    bool ok = true;
    for (const unsigned channel : configuration_.brakeChannels) {
        ok = digitalOutput_.digitalWrite(configuration_.digitalOutput.subdevice, channel, level) &&
            ok;
    }
    return ok;
}

void DaqRobot::enterSafeState() noexcept
{
    active_ = false;
    if (configured_) {
        writeZeroForce();
        writeBrakes(false);
    }
}

void DaqRobot::latch(RobotFault fault) noexcept
{
    if (fault_ == RobotFault::None) {
        fault_ = fault;
    }
    enterSafeState();
}

} // namespace genu::hardware
