#pragma once

// Faults on demand (genu-cli experiment and session run --fault KIND@SECONDS, the fault campaign),
// so that anyone can see what a fault does (design/cli.md). Each kind maps onto the twin's own
// injected faults (sim_robot.hpp) or the worker's stalls (worker.hpp):
//   encoder-freeze             q23's counter stops; the card reports it (the drives are disabled)
//   encoder-freeze-unreported  the same without the report: the supervisor's plausibility check
//   finds it encoder-jump               q33's counter jumps 250 counts (5 mm) without a report
//   drive-fault                q42's drive loses its enable and reports it
//   command-loss               writes stop reaching the drives: the drives' watchdog trips
//   knock                      a 200 N push backwards on the platform for 50 ms (a bump: 10 N s)
//   stall-MS                   the worker does not run for MS milliseconds (a machine stall)
//   db-unwritable              the recorder's writes fail from then on (session run only)
// The time is twin time (s), which for a session is session time.

#include "hardware/sim_robot.hpp"
#include "hardware/worker.hpp"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace genu::hardware {

enum class InjectedFaultKind : std::uint8_t {
    EncoderFreeze,
    EncoderFreezeUnreported,
    EncoderJump,
    DriveFault,
    CommandLoss,
    Knock,
    Stall,
    DatabaseUnwritable,
};

struct InjectedFault {
    InjectedFaultKind kind = InjectedFaultKind::Knock;
    double at = 0.0;           // s
    double stallSeconds = 0.0; // Stall only
};

// "encoder-freeze", ..., "stall" (without the milliseconds), "db-unwritable".
const char* injectedFaultName(InjectedFaultKind kind) noexcept;
// The whole text, "stall-200" for a stall.
std::string injectedFaultText(const InjectedFault& fault);

// "KIND@SECONDS". Throws std::invalid_argument saying what is wrong (the kind, the time, the
// stall's length).
InjectedFault parseInjectedFault(std::string_view text);

// The twin's faults and the worker's stalls of `faults`; db-unwritable is the caller's (the
// recorder). Throws std::invalid_argument past kMaxInjectedStalls stalls.
void applyInjectedFaults(
    std::span<const InjectedFault> faults, SimRobotSettings& twin, WorkerSettings& worker);

} // namespace genu::hardware
