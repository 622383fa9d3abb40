// genu-cli fault-campaign (docs/safety.md): every fault kind in every supervisor state, measured on
// the twin's truth (app/session/fault_campaign.hpp). The sessions are recorded in a temporary
// clinic of their own, removed afterwards. JSON (--json): {seed, runs:[...], worst:{...}}; else a
// table.
#include "app/cli/cli_error.hpp"
#include "app/cli/command.hpp"
#include "app/session/fault_campaign.hpp"
#include "core/json/json_writer.hpp"

#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <stdexcept>
#include <unistd.h>

namespace genu::cli {

namespace {

// A clinic in a fresh temporary directory: the administrator, a therapist; removed with the
// directory.
class TemporaryClinic {
public:
    TemporaryClinic()
    {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "genu-campaign-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) {
            throw CliError(
                ExitCode::ComputationFailed, "fault-campaign: cannot create a temporary directory");
        }
        directory_ = pattern;
        settings_ =
            database::ConnectionSettings::fromUrl((directory_ / "campaign.sqlite").string());
        // The only other writer is the campaign's own db-unwritable lock: waiting the default 5 s
        // for it at every write would make each such run last minutes of wall time, and the hold
        // it leads to is the same one recorder period after the refused write.
        settings_.busyTimeoutMs = kBusyTimeoutMs;
        database::DatabaseOptions options;
        options.passwordCost = database::PasswordCost::Minimum;
        db_ = database::ClinicDatabase::initialise(settings_, "admin", kPassword, options);
        const database::Actor admin = db_->users().authenticate("admin", kPassword);
        db_->users().createUser(admin, "campaign", clinical::Role::Therapist, kPassword);
        therapist_ = db_->users().authenticate("campaign", kPassword);
    }
    ~TemporaryClinic()
    {
        db_.reset();
        std::error_code ignored;
        std::filesystem::remove_all(directory_, ignored);
    }
    TemporaryClinic(const TemporaryClinic&) = delete;
    TemporaryClinic& operator=(const TemporaryClinic&) = delete;

    database::ClinicDatabase& db() { return *db_; }
    const database::Actor& therapist() const { return therapist_; }
    const database::ConnectionSettings& settings() const { return settings_; }

private:
    static constexpr const char* kPassword = "campaign-password-1";
    static constexpr int kBusyTimeoutMs = 50;
    std::filesystem::path directory_;
    database::ConnectionSettings settings_;
    std::unique_ptr<database::ClinicDatabase> db_;
    database::Actor therapist_;
};

hardware::InjectedFaultKind kindOption(const std::string& text)
{
    try {
        return hardware::parseInjectedFault(text + (text.rfind("stall", 0) == 0 ? "-200@0" : "@0"))
            .kind;
    } catch (const std::invalid_argument& e) {
        throw badInput(std::string("option --kind: ") + e.what());
    }
}

session::CampaignState stateOption(const std::string& text)
{
    for (int s = 0; s <= static_cast<int>(session::CampaignState::Recovery); ++s) {
        if (text == session::campaignStateName(static_cast<session::CampaignState>(s))) {
            return static_cast<session::CampaignState>(s);
        }
    }
    throw badInput("option --state: '" + text +
        "' (transfer, running, running-loaded, pause, resume, e-stop, recovery)");
}

void optional(json::JsonWriter& w, const char* key, const std::optional<double>& v)
{
    if (v) {
        w.key(key).value(*v);
    } else {
        w.key(key).null();
    }
}

void writeJson(
    const session::CampaignOptions& o, const std::vector<session::CampaignResult>& results)
{
    json::JsonWriter w;
    w.beginObject();
    w.key("seed").value(static_cast<long long>(o.seed));
    w.key("hold_window_s").value(o.holdWindowSeconds);
    w.key("runs").beginArray();
    for (const session::CampaignResult& r : results) {
        w.beginObject();
        w.key("protocol").value(r.cell.protocol);
        w.key("estimator").value(r.cell.estimator);
        w.key("state").value(session::campaignStateName(r.cell.state));
        w.key("fault").value(hardware::injectedFaultText(r.cell.fault));
        w.key("at_s").value(r.cell.fault.at);
        w.key("leg_kg").value(r.cell.legKg);
        w.key("latched").value(r.latched);
        w.key("held").value(r.held);
        w.key("drives_disabled").value(r.drivesDisabled);
        optional(w, "time_to_hold_s", r.timeToHoldS);
        w.key("displacement_mm").value(r.displacementMm);
        w.key("settled_displacement_mm").value(r.settledDisplacementMm);
        w.key("held_drift_mm").value(r.heldDriftMm);
        optional(w, "force_step_n", r.forceStepN);
        optional(w, "force_step_after_n", r.forceStepAfterN);
        w.key("estimate_before").value(r.estimateBeforeKg);
        w.key("estimate_hold_deviation").value(r.estimateHoldDeviationKg);
        optional(w, "estimate_recovery_deviation", r.estimateRecoveryDeviationKg);
        if (r.recordComplete) {
            w.key("record_complete").value(*r.recordComplete);
        } else {
            w.key("record_complete").null();
        }
        w.endObject();
    }
    w.endArray();
    w.endObject();
    std::cout << w.str() << "\n";
}

// One line per state and fault kind: the worst of its runs.
void writeTable(const std::vector<session::CampaignResult>& results)
{
    struct Worst {
        int runs = 0, held = 0, disabled = 0, recovered = 0;
        double hold = 0.0, drift = 0.0, displacement = 0.0, settled = 0.0, step = 0.0,
               stepAfter = 0.0, estimate = 0.0, recovery = 0.0;
        bool incomplete = false;
    };
    std::map<std::pair<std::string, std::string>, Worst> table;
    for (const session::CampaignResult& r : results) {
        Worst& w = table[{session::campaignStateName(r.cell.state),
            hardware::injectedFaultName(r.cell.fault.kind)}];
        ++w.runs;
        w.held += r.held ? 1 : 0;
        w.disabled += r.drivesDisabled ? 1 : 0;
        w.hold = std::max(w.hold, r.timeToHoldS.value_or(0.0));
        w.drift = std::max(w.drift, r.heldDriftMm);
        w.displacement = std::max(w.displacement, r.displacementMm);
        w.settled = std::max(w.settled, r.settledDisplacementMm);
        w.step = std::max(w.step, r.forceStepN.value_or(0.0));
        w.stepAfter = std::max(w.stepAfter, r.forceStepAfterN.value_or(0.0));
        w.estimate = std::max(w.estimate, r.estimateHoldDeviationKg);
        w.recovery = std::max(w.recovery, r.estimateRecoveryDeviationKg.value_or(0.0));
        w.recovered += r.estimateRecoveryDeviationKg ? 1 : 0;
        w.incomplete = w.incomplete || (r.recordComplete && !*r.recordComplete);
    }
    std::cout << "| state | fault | runs | held | drives off | time to hold (s) | held drift "
                 "(mm) | displacement (mm) | settled (mm) | "
                 "force step at take-over (N) | force step after (N) | estimate in hold (kg) | "
                 "after recovery (kg) | records |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::cout << std::fixed << std::setprecision(2);
    for (const auto& [key, w] : table) {
        std::cout << "| " << key.first << " | " << key.second << " | " << w.runs << " | " << w.held
                  << " | " << w.disabled << " | " << w.hold << " | " << w.drift << " | "
                  << w.displacement << " | " << w.settled << " | " << w.step << " | " << w.stepAfter
                  << " | " << w.estimate << " | ";
        if (w.recovered > 0) {
            std::cout << w.recovery;
        } else {
            std::cout << "-"; // nothing could be resumed (drives off) or nothing held
        }
        std::cout << " | " << (w.incomplete ? "INCOMPLETE" : "complete") << " |\n";
    }
}

int runCampaign(const Arguments& args)
{
    session::CampaignOptions o;
    const long seed = args.integer("seed", 1);
    if (seed < 0) {
        throw badInput("option --seed: must be >= 0");
    }
    o.seed = static_cast<std::uint64_t>(seed);
    o.protocols = args.values("protocol");
    for (const std::string& k : args.values("kind")) {
        o.kinds.push_back(kindOption(k));
    }
    for (const std::string& s : args.values("state")) {
        o.states.push_back(stateOption(s));
    }
    if (args.has("estimator")) {
        o.estimators = {args.choice("estimator", {"wls", "rls"}, "wls")};
    }
    TemporaryClinic clinic;
    std::vector<std::string> shipped;
    for (const clinical::ProtocolVersion& v : clinic.db().protocols().list(clinic.therapist())) {
        if (v.origin == clinical::ProtocolOrigin::Template) {
            shipped.push_back(v.name);
        }
    }
    for (const std::string& p : o.protocols) {
        if (std::find(shipped.begin(), shipped.end(), p) == shipped.end()) {
            throw badInput("option --protocol: no shipped protocol named '" + p + "'");
        }
    }
    std::vector<session::CampaignResult> results;
    for (const session::CampaignCell& cell : session::campaignCells(o, shipped)) {
        try {
            results.push_back(session::runCampaignCell(
                clinic.db(), clinic.therapist(), clinic.settings(), cell, o));
        } catch (const std::exception& e) {
            throw CliError(ExitCode::ComputationFailed,
                "fault-campaign: " + cell.protocol + ", " + session::campaignStateName(cell.state) +
                    ", " + hardware::injectedFaultText(cell.fault) + ": " + e.what());
        }
        std::cerr << "fault-campaign: " << results.size() << " " << cell.protocol << " "
                  << session::campaignStateName(cell.state) << " "
                  << hardware::injectedFaultText(cell.fault) << ": " << results.back().latched
                  << "\n";
    }
    if (args.flag("json")) {
        writeJson(o, results);
    } else {
        writeTable(results);
    }
    return 0;
}

} // namespace

Command faultCampaignCommand()
{
    return {
        {"fault-campaign",
            "every fault kind in every supervisor state on the twin, each run measured "
            "(docs/safety.md)",
            {
                {"seed", "N", "random times and legs (default 1)"},
                {"protocol", "NAME", "only this shipped protocol (repeatable; default: all)", true},
                {"kind", "KIND", "only this fault kind (repeatable; default: all)", true},
                {"state", "NAME",
                    "only this state: transfer, running, running-loaded, pause, resume, e-stop, "
                    "recovery (repeatable)",
                    true},
                {"estimator", "wls|rls", "only this estimator (default: both)"},
                {"json", "", "JSON on stdout instead of the table"},
            }},
        runCampaign};
}

} // namespace genu::cli
