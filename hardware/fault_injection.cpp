#include "hardware/fault_injection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace genu::hardware {

namespace {

constexpr int kEncoderActuator = 1;       // q23
constexpr int kJumpActuator = 2;          // q33
constexpr int kDriveActuator = 3;         // q42
constexpr std::int64_t kJumpCounts = 250; // 5 mm on an external limb
constexpr double kKnockForceN = 200.0;
constexpr double kKnockSeconds = 0.05;
constexpr double kLongestStallS = 10.0;

constexpr std::array<InjectedFaultKind, 8> kKinds{InjectedFaultKind::EncoderFreeze,
    InjectedFaultKind::EncoderFreezeUnreported, InjectedFaultKind::EncoderJump,
    InjectedFaultKind::DriveFault, InjectedFaultKind::CommandLoss, InjectedFaultKind::Knock,
    InjectedFaultKind::Stall, InjectedFaultKind::DatabaseUnwritable};

double number(std::string_view text, const char* what)
{
    const std::string s(text);
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) {
        throw std::invalid_argument(std::string(what) + " '" + s + "' is not a number");
    }
    return v;
}

} // namespace

const char* injectedFaultName(InjectedFaultKind kind) noexcept
{
    switch (kind) {
    case InjectedFaultKind::EncoderFreeze:
        return "encoder-freeze";
    case InjectedFaultKind::EncoderFreezeUnreported:
        return "encoder-freeze-unreported";
    case InjectedFaultKind::EncoderJump:
        return "encoder-jump";
    case InjectedFaultKind::DriveFault:
        return "drive-fault";
    case InjectedFaultKind::CommandLoss:
        return "command-loss";
    case InjectedFaultKind::Knock:
        return "knock";
    case InjectedFaultKind::Stall:
        return "stall";
    case InjectedFaultKind::DatabaseUnwritable:
        return "db-unwritable";
    }
    return "unknown";
}

std::string injectedFaultText(const InjectedFault& f)
{
    if (f.kind == InjectedFaultKind::Stall) {
        return "stall-" + std::to_string(static_cast<long>(std::lround(f.stallSeconds * 1e3)));
    }
    return injectedFaultName(f.kind);
}

InjectedFault parseInjectedFault(std::string_view text)
{
    const std::size_t at = text.find('@');
    if (at == std::string_view::npos) {
        throw std::invalid_argument(
            "'" + std::string(text) + "': expected KIND@SECONDS, e.g. knock@12.5");
    }
    const std::string_view kind = text.substr(0, at);
    InjectedFault f;
    f.at = number(text.substr(at + 1), "the time");
    if (f.at < 0.0) {
        throw std::invalid_argument(
            "the time " + std::string(text.substr(at + 1)) + " s is negative");
    }
    if (kind.rfind("stall-", 0) == 0) {
        f.kind = InjectedFaultKind::Stall;
        const double ms = number(kind.substr(6), "the stall's length");
        if (!(ms > 0.0) || ms > kLongestStallS * 1e3) {
            throw std::invalid_argument(
                "the stall's length must be 1..10000 ms, not " + std::string(kind.substr(6)));
        }
        f.stallSeconds = ms * 1e-3;
        return f;
    }
    for (InjectedFaultKind k : kKinds) {
        if (k != InjectedFaultKind::Stall && kind == injectedFaultName(k)) {
            f.kind = k;
            return f;
        }
    }
    throw std::invalid_argument("unknown fault '" + std::string(kind) +
        "' (encoder-freeze, encoder-freeze-unreported, encoder-jump, drive-fault, command-loss, "
        "knock, stall-MS, db-unwritable)");
}

void applyInjectedFaults(
    std::span<const InjectedFault> faults, SimRobotSettings& twin, WorkerSettings& worker)
{
    std::vector<InjectedStall> stalls(worker.stalls.begin(),
        worker.stalls.begin() + static_cast<std::ptrdiff_t>(worker.stallCount));
    for (const InjectedFault& f : faults) {
        SimFault s;
        s.time = f.at;
        switch (f.kind) {
        case InjectedFaultKind::EncoderFreeze:
        case InjectedFaultKind::EncoderFreezeUnreported:
            s.kind = SimFaultKind::EncoderFreeze;
            s.actuator = kEncoderActuator;
            s.reported = f.kind == InjectedFaultKind::EncoderFreeze;
            break;
        case InjectedFaultKind::EncoderJump:
            s.kind = SimFaultKind::EncoderJump;
            s.actuator = kJumpActuator;
            s.counts = kJumpCounts;
            s.reported = false;
            break;
        case InjectedFaultKind::DriveFault:
            s.kind = SimFaultKind::DriveFault;
            s.actuator = kDriveActuator;
            break;
        case InjectedFaultKind::CommandLoss:
            s.kind = SimFaultKind::CommandTimeout;
            break;
        case InjectedFaultKind::Knock:
            s.kind = SimFaultKind::ExternalForce;
            s.duration = kKnockSeconds;
            s.wrench.force = Eigen::Vector3d(-kKnockForceN, 0.0, 0.0);
            s.reported = false;
            break;
        case InjectedFaultKind::Stall:
            stalls.push_back({f.at, f.stallSeconds});
            continue;
        case InjectedFaultKind::DatabaseUnwritable:
            continue;
        }
        twin.faults.push_back(s);
    }
    if (stalls.size() > worker.stalls.size()) {
        throw std::invalid_argument("at most 16 injected stalls");
    }
    std::stable_sort(stalls.begin(), stalls.end(),
        [](const InjectedStall& a, const InjectedStall& b) { return a.at < b.at; });
    std::copy(stalls.begin(), stalls.end(), worker.stalls.begin());
    worker.stallCount = stalls.size();
}

} // namespace genu::hardware
