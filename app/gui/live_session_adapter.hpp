#pragma once

// ui::LiveSession over the session runner (app/session/session_runner.hpp): the GUI's live view
// drives the same code as `genu-cli session run`. Samples come from the worker's GUI ring, events
// from its events ring (logged to the session as they are taken), status from the runner's atomics.
// All calls on the GUI thread. A fast session ticks on a thread of the runner.

#include "app/gui/signed_in_actor.hpp"
#include "app/session/session_runner.hpp"
#include "database/clinic_database.hpp"
#include "ui/services/live_session.hpp"

#include <functional>
#include <memory>
#include <optional>

namespace genu::gui {

class WorkerLiveSession final : public ui::LiveSession {
public:
    // db and actor outlive the adapter; the recorder opens its own connection with db's settings.
    WorkerLiveSession(database::ClinicDatabase& db, const SignedInActor& actor);
    ~WorkerLiveSession() override;

    std::vector<ui::PreflightCheck> preflight(const ui::LiveSetup& setup) override;
    void start(const ui::LiveSetup& setup) override;
    void pause() override;
    void resume() override;
    void stop() override;
    void emergencyStop() override;
    void acknowledge(std::uint32_t sequence) override;
    void resetEstimate() override;
    void setGuidance(double percent) override;
    void annotate(const std::string& text) override;
    std::size_t takeSamples(std::span<telemetry::Sample> out) override;
    std::vector<ui::LiveEvent> takeEvents() override;
    ui::LiveStatus status() const override;
    std::optional<std::int64_t> finish() override;

    // The runner of the current (or last) session; null before the first start. For tests and the
    // composition (e.g. the worker tick at which a command was queued).
    session::SessionRunner* runner() noexcept { return runner_.get(); }

    // Where sessions run: the DAQ configuration file of the real robot, or empty for the digital
    // twin (the default). Asked at every pre-flight check and start, so a change in the settings
    // applies to the next session.
    void setRobot(std::function<std::string()> daqConfiguration)
    {
        daqConfiguration_ = std::move(daqConfiguration);
    }

private:
    session::SessionRequest request(const ui::LiveSetup& setup) const;
    session::SessionRunner& active(const char* doing);

    database::ClinicDatabase& db_;
    const SignedInActor& actor_;
    std::function<std::string()> daqConfiguration_;
    std::unique_ptr<session::SessionRunner> runner_;
    bool finished_ = false;
    std::string legMassNote_; // the finished session's reason for not measuring the leg
    std::optional<clinical::RecordedTracking> tracking_; // the finished session's figures
    bool rehearsal_ = false;
    std::optional<std::int64_t> finishedId_;
    std::optional<double> guidancePercent_; // the therapist's, of a guided exercise
};

} // namespace genu::gui
