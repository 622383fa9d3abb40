#pragma once

// The JSON a session's record holds (database/session_repository: sessions.estimator_parameters,
// .gains, .summary): written once when the session starts and once when it ends. The summary is
// `experiment`'s metrics and what the patient history and the review read back (the leg as weighed
// with its band, the range of motion, the Lachman displacement, the tracking figures over every
// tick, the faults and the loop's alarms).

#include "app/session/session_preparation.hpp"
#include "app/session/session_tick_handler.hpp"
#include "core/clinical/session_record.hpp"
#include "core/control/reduced_model.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>

namespace genu::database {
class SessionRecorder;
} // namespace genu::database

namespace genu::hardware {
class ControlLoop;
class Worker;
} // namespace genu::hardware

namespace genu::session {

// sessions.estimator_parameters: the estimator, its options and the leg model the session ran
// with (what recordedEstimation() rebuilds the re-analysis from).
std::string estimatorParametersJson(const SessionPreparation& preparation,
    const control::ReducedModel& model, bool onDaq, ClockMode clock);
// sessions.gains: the PD gains and force limits.
std::string gainsJson(const control::ControlSettings& control);

// What the summary is made of, once the worker has stopped.
struct SummarySources {
    const SessionPreparation& preparation;
    const SessionTickHandler& handler;
    const control::ReducedModel& model;
    const hardware::ControlLoop& loop;
    const hardware::Worker& worker;
    const database::SessionRecorder* recorder = nullptr; // none for a rehearsal
    std::optional<std::int64_t> sessionId;
    clinical::SessionStatus status = clinical::SessionStatus::Completed;
    double periodSeconds = 0.01;
    bool realtime = false;
    bool onDaq = false;
    std::string recorderAlarm;
    std::span<const std::pair<double, std::string>> faults; // (t, fault name) of every latch
};

// sessions.summary.
std::string summaryJson(const SummarySources& s);

} // namespace genu::session
