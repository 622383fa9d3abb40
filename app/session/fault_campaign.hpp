#pragma once

// The fault campaign (genu-cli fault-campaign; docs/safety.md): every fault kind of
// hardware/fault_injection.hpp injected in every supervisor state a patient meets it in, at random
// times, on the shipped protocols with a 3-8 kg leg (recorded sessions on the digital twin, fast
// clock) and at the loaded peak of the paper's experiment (25 kg on the platform), each run
// measured on the twin's truth:
//   - whether and what it latched, and the time from the injection to the hold;
//   - the largest displacement of the platform's centre from where it was when the hold began,
//     over the next holdWindowSeconds (the true pose, not the measured one);
//   - while the robot held still on purpose before anything latched, the largest displacement
//     from where it came to rest (a frozen counter in a hold is found once it drifts);
//   - the same at the end of the window (its last settledSeconds): what is left once an external
//     push has ended (a knock moves the platform while it pushes, by the push over the hold's
//     stiffness; that part is physics, not the hold's doing);
//   - the largest tick-to-tick step of the force command the drives received over the hold's
//     take-over (from the last tick before the hold to takeOverSeconds after it), and apart from it
//     over the rest of the window, where the hold is a PD answering whatever still moves the
//     platform (not counted when the drives were disabled: their force falls to zero on purpose);
//   - the leg-mass estimate the compensation used: its largest deviation from the one before the
//     injection during the hold, and after an acknowledgement and a resume, from the resume to the
//     first tick of running again (what the compensation continues with; from then on the
//     estimator learns again, as it should);
//   - for a session, whether its record is complete (one sample per tick, a status, a summary).
// The states: transfer (the re-planned move onto the path), running, running-loaded (the
// experiment, 25 kg), pause, resume (its ramp back), e-stop (while stopping) and recovery (the
// re-planned move after an acknowledged knock).

#include "database/clinic_database.hpp"
#include "hardware/fault_injection.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace genu::session {

enum class CampaignState : std::uint8_t {
    Transfer,
    Running,
    RunningLoaded,
    Pause,
    Resume,
    EmergencyStop,
    Recovery
};
const char* campaignStateName(CampaignState state) noexcept;

struct CampaignCell {
    std::string protocol;  // a shipped protocol's name, or "paper-payload" (RunningLoaded)
    std::string estimator; // wls or rls
    CampaignState state = CampaignState::Running;
    hardware::InjectedFault fault;
    double commandAt = 0.0; // s: the pause, e-stop or first fault that puts the session in `state`
    double legKg = 0.0;     // the twin's leg (sessions)
};

struct CampaignResult {
    CampaignCell cell;
    std::string latched =
        "none";        // the supervisor's fault, "recording-hold" for the recorder's, "none"
    bool held = false; // a hold followed the injection
    bool drivesDisabled = false;
    std::optional<double> timeToHoldS;
    double displacementMm = 0.0; // of the platform's centre, true pose, from the hold's start
    double settledDisplacementMm = 0.0; // the same over the window's last settledSeconds
    // From the injection until anything latched (or the run ended), while the robot held still
    // on purpose (paused, emergency-stopped, held): the largest displacement from where the
    // platform came to rest (a counter frozen on a platform that never moves reads the truth; one
    // the platform drifts on is found only once the drift shows).
    double heldDriftMm = 0.0;
    std::optional<double> forceStepN;      // over the take-over; none when the drives were disabled
    std::optional<double> forceStepAfterN; // over the rest of the hold window
    double estimateBeforeKg = 0.0;
    double estimateHoldDeviationKg = 0.0;
    std::optional<double> estimateRecoveryDeviationKg; // none when nothing could be resumed
    std::optional<bool> recordComplete;                // sessions only
    std::string note;
};

struct CampaignOptions {
    std::uint64_t seed = 1;
    std::vector<std::string> protocols;             // empty: every shipped protocol
    std::vector<hardware::InjectedFaultKind> kinds; // empty: every kind
    std::vector<CampaignState> states;              // empty: every state
    std::vector<std::string> estimators{"wls", "rls"};
    double holdWindowSeconds = 2.0;
    double recoverySeconds = 5.0;
    double settledSeconds = 1.0;  // the end of the window where a push has long ended
    double takeOverSeconds = 0.2; // the supervisor's holdBlendSeconds: the hold's take-over
};

// The cells of a campaign (random times and legs from the seed); no run yet.
std::vector<CampaignCell> campaignCells(
    const CampaignOptions& options, const std::vector<std::string>& shippedProtocols);

// Runs one cell: a session recorded in db (as the actor; settings open the recorder's connection)
// on the twin, or the paper experiment for RunningLoaded. Throws what SessionRunner throws.
CampaignResult runCampaignCell(database::ClinicDatabase& db, const database::Actor& therapist,
    const database::ConnectionSettings& settings, const CampaignCell& cell,
    const CampaignOptions& options);

} // namespace genu::session
