#include "app/session/fault_campaign.hpp"

#include "app/session/session_runner.hpp"
#include "core/clinical/leg_mass_model.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/paper_experiment.hpp"
#include "hardware/sim_robot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <chrono>
#include <random>
#include <thread>

namespace genu::session {

namespace {

using safety::SafetyState;

constexpr double kTransferFaultAt = 0.25;   // s: inside the 0.5 s move onto the path
constexpr double kStateAfterCommandS = 1.5; // s: a pause is held, an e-stop has begun, ...
constexpr double kResumeAfterPauseS = 2.0;
constexpr double kFaultAfterResumeS = 0.2;        // inside the resume's re-planned move
constexpr double kFaultAfterEmergencyStopS = 0.1; // inside the 0.2 s stop
constexpr double kAcknowledgeAfterS = 2.5;        // recovery: after the first fault (a knock)
constexpr double kResumeAfterAcknowledgeS = 0.5;
constexpr double kFaultAfterRecoveryS = 0.2;    // inside the recovery's re-planned move
constexpr double kExperimentLoadedFrom = 150.0; // s of the paper experiment: stage 2, 25 kg on
constexpr double kExperimentLoadedTo = 200.0;
constexpr double kRecordingPace = 4.0; // x real time, once the database is unwritable

// One tick, as the campaign sees the twin and the controller.
struct Probe {
    double t = 0.0;
    SafetyState state = SafetyState::Idle;
    bool recordingHold = false;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero(); // true (x_m, z_m)
    model::ActuatorVector applied =
        model::ActuatorVector::Zero(); // the force command the drives received
    double estimate = 0.0;
    bool drivesEnabled = true;
};

bool holding(const Probe& p, hardware::InjectedFaultKind kind)
{
    if (kind == hardware::InjectedFaultKind::DatabaseUnwritable) {
        // The recording hold is a pause: it decelerates along the path for pauseDuration first, on
        // purpose; the hold is from where it came to rest.
        return p.recordingHold && p.state == SafetyState::Paused;
    }
    return p.state == SafetyState::Fault;
}

// A cell's own random stream, from the campaign's seed and the cell's name alone: a cell draws the
// same times and leg whatever else runs with it (`--state`, `--kind`, `--protocol` reproduce a run
// of the full campaign).
std::mt19937_64 cellRandom(std::uint64_t seed, CampaignState state, const std::string& protocol,
    const std::string& estimator, hardware::InjectedFaultKind kind)
{
    auto fnv1a = [](const std::string& text) {
        std::uint64_t h = 14695981039346656037ull;
        for (const char c : text) {
            h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        }
        return h;
    };
    const std::uint64_t p = fnv1a(protocol), e = fnv1a(estimator);
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
        static_cast<std::uint32_t>(state), static_cast<std::uint32_t>(p),
        static_cast<std::uint32_t>(p >> 32), static_cast<std::uint32_t>(e),
        static_cast<std::uint32_t>(e >> 32), static_cast<std::uint32_t>(kind)};
    return std::mt19937_64(sequence);
}

double uniform(std::mt19937_64& random, double from, double to)
{
    return std::uniform_real_distribution<double>(from, to)(random);
}

// The metrics of one run from its probes: the injection at injectedAt, the hold window after the
// hold began, and (from recoverFrom on, when given) the running after a resume.
void analyse(const std::vector<Probe>& probes, double injectedAt, double estimateBefore,
    const CampaignOptions& o, CampaignResult& r)
{
    r.estimateBeforeKg = estimateBefore;
    const auto trip = std::find_if(probes.begin(), probes.end(),
        [&](const Probe& p) { return p.t >= injectedAt - 1e-9 && holding(p, r.cell.fault.kind); });
    const auto injected = std::find_if(
        probes.begin(), probes.end(), [&](const Probe& p) { return p.t >= injectedAt - 1e-9; });
    // Before anything latched, while the robot held still on purpose (a pause, an emergency stop,
    // a held alarm; not the path's end): how far it moved from where it came to rest, unseen.
    auto still = [](SafetyState state) {
        return state == SafetyState::Paused || state == SafetyState::EmergencyStopped ||
            state == SafetyState::Held;
    };
    const Probe* rest = nullptr;
    for (auto it = injected; it != trip; ++it) {
        if (!still(it->state)) {
            rest = nullptr;
            continue;
        }
        rest = rest == nullptr ? &*it : rest;
        r.heldDriftMm = std::max(r.heldDriftMm, 1e3 * (it->centre - rest->centre).norm());
    }
    if (trip == probes.end()) {
        return;
    }
    r.held = true;
    r.timeToHoldS = trip->t - injectedAt;
    double step = 0.0, stepAfter = 0.0;
    for (auto it = trip; it != probes.end() && it->t <= trip->t + o.holdWindowSeconds; ++it) {
        const double displacement = 1e3 * (it->centre - trip->centre).norm();
        r.displacementMm = std::max(r.displacementMm, displacement);
        if (it->t >= trip->t + o.holdWindowSeconds - o.settledSeconds) {
            r.settledDisplacementMm = std::max(r.settledDisplacementMm, displacement);
        }
        r.estimateHoldDeviationKg =
            std::max(r.estimateHoldDeviationKg, std::abs(it->estimate - estimateBefore));
        r.drivesDisabled = r.drivesDisabled || !it->drivesEnabled;
        if (it != probes.begin()) {
            // The take-over: the ticks the supervisor slews (holdElapsed < holdBlendSeconds).
            double& largest = it->t < trip->t + o.takeOverSeconds - 1e-9 ? step : stepAfter;
            largest =
                std::max(largest, (it->applied - std::prev(it)->applied).cwiseAbs().maxCoeff());
        }
    }
    if (!r.drivesDisabled) {
        r.forceStepN = step;
        r.forceStepAfterN = stepAfter;
    }
}

void recoveryDeviation(const std::vector<Probe>& probes, double from, double estimateBefore,
    const CampaignOptions& o, CampaignResult& r)
{
    // From the resume through the re-planned move back onto the path to the first tick of running:
    // the estimate the compensation continues with. (Once running, the estimator learns again, and
    // moves towards the leg as it should: that is not the fault's doing.)
    // None when the resume was refused (a hardware fault, a blind counter): nothing recovered.
    double deviation = 0.0;
    for (const Probe& p : probes) {
        if (p.t < from || p.t > from + o.recoverySeconds) {
            continue;
        }
        deviation = std::max(deviation, std::abs(p.estimate - estimateBefore));
        if (p.state == SafetyState::Running) {
            r.estimateRecoveryDeviationKg = deviation;
            return;
        }
    }
}

std::string patientFor(database::ClinicDatabase& db, const database::Actor& therapist, double legKg)
{
    // A patient whose expected leg (the estimate's prior) is a tenth lighter than the twin's.
    const clinical::LegModel leg;
    const double bodyMass = std::round(legKg / 1.1 / leg.bodyMassFraction);
    const std::string mrn = "CAMPAIGN-" + std::to_string(static_cast<long>(bodyMass));
    try {
        db.patients().get(therapist, mrn);
    } catch (const database::DatabaseError&) {
        clinical::PatientRecord p;
        p.mrn = mrn;
        p.givenName = "Campaign";
        p.familyName = "Patient";
        p.birthDate = "1975-06-01";
        p.sex = "x";
        p.affectedSide = "right";
        p.bodyMassKg = bodyMass;
        db.patients().add(therapist, p);
    }
    return mrn;
}

CampaignResult runExperimentCell(const CampaignCell& cell, const CampaignOptions& o)
{
    CampaignResult r;
    r.cell = cell;
    hardware::ExperimentOptions e = hardware::defaultExperimentOptions();
    e.controller = cell.estimator == "wls" ? hardware::ExperimentController::WindowLeastSquares
                                           : hardware::ExperimentController::RecursiveLeastSquares;
    e.faults = {cell.fault};
    e.keepTrace = true;
    e.holdAfterFaultSeconds = o.holdWindowSeconds + 0.5;
    const hardware::ExperimentResult run = hardware::runPaperExperiment(e);
    std::vector<Probe> probes;
    probes.reserve(run.trace.size());
    double before = 0.0;
    for (const hardware::TraceRow& row : run.trace) {
        Probe p;
        p.t = row.t;
        p.state = row.state;
        p.centre = Eigen::Vector2d(row.poseTrue[0], row.poseTrue[1]);
        p.applied = model::ActuatorVector(row.tau.data());
        p.estimate = row.theta[0];
        if (row.t < cell.fault.at) {
            before = p.estimate;
        }
        probes.push_back(p);
    }
    if (!run.completed) {
        r.latched = run.fault;
    }
    analyse(probes, cell.fault.at, before, o, r);
    // The experiment's hardware faults disable the drives (their force is zero by design).
    for (const char* hardware :
        {"encoder-fault", "drive-fault", "command-timeout", "device-error"}) {
        if (r.latched == hardware) {
            r.drivesDisabled = true;
            r.forceStepN.reset();
        }
    }
    r.note = "paper experiment, 25 kg on the platform; no operator to acknowledge";
    return r;
}

} // namespace

const char* campaignStateName(CampaignState state) noexcept
{
    switch (state) {
    case CampaignState::Transfer:
        return "transfer";
    case CampaignState::Running:
        return "running";
    case CampaignState::RunningLoaded:
        return "running-loaded";
    case CampaignState::Pause:
        return "pause";
    case CampaignState::Resume:
        return "resume";
    case CampaignState::EmergencyStop:
        return "e-stop";
    case CampaignState::Recovery:
        return "recovery";
    }
    return "unknown";
}

std::vector<CampaignCell> campaignCells(
    const CampaignOptions& o, const std::vector<std::string>& shippedProtocols)
{
    using Kind = hardware::InjectedFaultKind;
    std::vector<Kind> kinds = o.kinds;
    if (kinds.empty()) {
        kinds = {Kind::EncoderFreeze, Kind::EncoderFreezeUnreported, Kind::EncoderJump,
            Kind::DriveFault, Kind::CommandLoss, Kind::Knock, Kind::Stall,
            Kind::DatabaseUnwritable};
    }
    std::vector<CampaignState> states = o.states;
    if (states.empty()) {
        states = {CampaignState::Transfer, CampaignState::Running, CampaignState::RunningLoaded,
            CampaignState::Pause, CampaignState::Resume, CampaignState::EmergencyStop,
            CampaignState::Recovery};
    }
    const std::vector<std::string>& protocols =
        o.protocols.empty() ? shippedProtocols : o.protocols;
    constexpr std::array<double, 3> kStalls{0.02, 0.06, 0.2};
    std::vector<CampaignCell> cells;
    for (CampaignState state : states) {
        const std::vector<std::string> where = state == CampaignState::RunningLoaded
            ? std::vector<std::string>{"paper-payload"}
            : protocols;
        for (const std::string& protocol : where) {
            for (const std::string& estimator : o.estimators) {
                for (Kind kind : kinds) {
                    if (state == CampaignState::RunningLoaded && kind == Kind::DatabaseUnwritable) {
                        continue; // the experiment records nothing
                    }
                    std::mt19937_64 random = cellRandom(o.seed, state, protocol, estimator, kind);
                    CampaignCell c;
                    c.protocol = protocol;
                    c.estimator = estimator;
                    c.state = state;
                    c.fault.kind = kind;
                    c.fault.stallSeconds = kStalls[std::uniform_int_distribution<std::size_t>(
                        0, kStalls.size() - 1)(random)];
                    c.legKg = uniform(random, 3.0, 8.0);
                    c.commandAt = uniform(random, 20.0, 30.0);
                    switch (state) {
                    case CampaignState::Transfer:
                        c.fault.at = kTransferFaultAt;
                        break;
                    case CampaignState::Running:
                        c.fault.at = c.commandAt;
                        break;
                    case CampaignState::RunningLoaded:
                        c.fault.at = uniform(random, kExperimentLoadedFrom, kExperimentLoadedTo);
                        break;
                    case CampaignState::Pause:
                        c.fault.at = c.commandAt + kStateAfterCommandS;
                        break;
                    case CampaignState::Resume:
                        c.fault.at = c.commandAt + kResumeAfterPauseS + kFaultAfterResumeS;
                        break;
                    case CampaignState::EmergencyStop:
                        c.fault.at = c.commandAt + kFaultAfterEmergencyStopS;
                        break;
                    case CampaignState::Recovery:
                        c.fault.at = c.commandAt + kAcknowledgeAfterS + kResumeAfterAcknowledgeS +
                            kFaultAfterRecoveryS;
                        break;
                    }
                    cells.push_back(c);
                }
            }
        }
    }
    return cells;
}

CampaignResult runCampaignCell(database::ClinicDatabase& db, const database::Actor& therapist,
    const database::ConnectionSettings& settings, const CampaignCell& cell,
    const CampaignOptions& o)
{
    if (cell.state == CampaignState::RunningLoaded) {
        return runExperimentCell(cell, o);
    }
    CampaignResult r;
    r.cell = cell;
    SessionRequest request;
    request.patientMrn = patientFor(db, therapist, cell.legKg);
    request.protocolName = cell.protocol;
    request.estimator = cell.estimator;
    request.clock = ClockMode::Fast;
    request.legMassKg = cell.legKg;
    request.faults = {cell.fault};
    if (cell.state == CampaignState::Recovery) {
        hardware::InjectedFault knock;
        knock.kind = hardware::InjectedFaultKind::Knock;
        knock.at = cell.commandAt;
        request.faults.push_back(knock);
    }
    SessionRunner runner(db, therapist, settings);
    runner.prepare(request);
    runner.start();
    const double period = runner.periodSeconds();
    const double end = cell.fault.at + o.holdWindowSeconds + 1.0 + o.recoverySeconds + 2.0;
    std::vector<Probe> probes;
    probes.reserve(static_cast<std::size_t>(end / period) + 10);
    double before = 0.0;
    bool paused = false, resumed = false, stopped = false, acknowledged = false,
         recoveryResumed = false;
    bool afterAcknowledged = false, afterResumed = false;
    std::optional<double> holdStart;
    std::optional<double> recoveryFrom;
    while (true) {
        runner.advance(1);
        if (cell.fault.kind == hardware::InjectedFaultKind::DatabaseUnwritable &&
            runner.progress().t >= cell.fault.at) {
            // The recorder drains on the wall clock: pace the session at a few times real time, so
            // that its refused writes (and the hold they lead to) come at a session time the
            // machine's speed does not decide.
            std::this_thread::sleep_for(std::chrono::duration<double>(period / kRecordingPace));
        }
        const SessionProgress now = runner.progress();
        const hardware::ControlLoop& loop = *runner.loop();
        Probe p;
        p.t = now.t;
        p.state = now.state;
        p.recordingHold = now.holdingForRecording;
        p.centre = Eigen::Vector2d(runner.twin()->state().pose[0], runner.twin()->state().pose[1]);
        p.applied = loop.lastSupervision().tau;
        p.estimate = loop.controller().estimate()[0];
        p.drivesEnabled = loop.lastSupervision().drivesEnabled;
        probes.push_back(p);
        // The estimate before the cell's own fault (in recovery: after the knock's recovery).
        if (now.t < cell.fault.at) {
            before = p.estimate;
        }
        // The commands that put the session in the cell's state.
        const bool pauses =
            cell.state == CampaignState::Pause || cell.state == CampaignState::Resume;
        if (pauses && !paused && now.t >= cell.commandAt) {
            runner.pause();
            paused = true;
        }
        if (cell.state == CampaignState::Resume && !resumed &&
            now.t >= cell.commandAt + kResumeAfterPauseS) {
            runner.resume();
            resumed = true;
        }
        if (cell.state == CampaignState::EmergencyStop && !stopped && now.t >= cell.commandAt) {
            runner.emergencyStop();
            stopped = true;
        }
        if (cell.state == CampaignState::Recovery && !acknowledged &&
            now.t >= cell.commandAt + kAcknowledgeAfterS) {
            runner.acknowledge(0);
            acknowledged = true;
        }
        if (cell.state == CampaignState::Recovery && !recoveryResumed &&
            now.t >= cell.commandAt + kAcknowledgeAfterS + kResumeAfterAcknowledgeS) {
            runner.resume();
            recoveryResumed = true;
        }
        // After the cell's own fault has held for the window: acknowledge, resume, and see the
        // estimate on.
        if (!holdStart && now.t >= cell.fault.at && holding(p, cell.fault.kind)) {
            holdStart = now.t;
            r.latched = cell.fault.kind == hardware::InjectedFaultKind::DatabaseUnwritable
                ? "recording-hold"
                : safety::safetyFaultName(loop.supervisor().fault());
        }
        if (holdStart && !afterAcknowledged && now.t >= *holdStart + o.holdWindowSeconds) {
            runner.acknowledge(0);
            afterAcknowledged = true;
        }
        if (holdStart && afterAcknowledged && !afterResumed &&
            now.t >= *holdStart + o.holdWindowSeconds + 0.5) {
            runner.resume();
            afterResumed = true;
            recoveryFrom = now.t;
        }
        if (now.t >= end || now.state == SafetyState::Completed ||
            now.state == SafetyState::Stopped) {
            break;
        }
    }
    analyse(probes, cell.fault.at, before, o, r);
    if (recoveryFrom) {
        recoveryDeviation(probes, *recoveryFrom, before, o, r);
    }
    const SessionOutcome outcome = runner.finish();
    if (outcome.sessionId) {
        const clinical::SessionRecord record = db.sessions().get(therapist, *outcome.sessionId);
        r.recordComplete =
            record.samples == static_cast<std::int64_t>(runner.progress().tick + 1) &&
            !record.summary.empty();
    }
    return r;
}

} // namespace genu::session
