#include "app/session/session_record_json.hpp"

#include "app/session/event_text.hpp"
#include "core/clinical/leg_mass_measurement.hpp"
#include "core/json/json_writer.hpp"
#include "database/session_recorder.hpp"
#include "hardware/control_loop.hpp"
#include "hardware/worker.hpp"

#include <array>

namespace genu::session {

namespace {

// What the session says of the leg's mass (docs/leg-mass.md): the estimate at the end of the
// weighing phase (stage 0, the patient relaxed), when it was measured there; never a number that
// only the prior or an estimator that never solved gave.
struct LegMassReport {
    std::optional<double> massKg;
    std::optional<double> sigmaKg;
    std::array<std::optional<double>, 3> centreOfMass{}; // m, where the moments were estimated
    std::string source;
    std::string reason; // why not measured
};

LegMassReport legMassReport(const SessionPreparation& p, const SessionMetrics& m)
{
    LegMassReport r;
    r.source = p.weighingPhaseAdded ? "weighing phase before the protocol"
                                    : "stage 0 (" +
            std::string(p.plan.type == trajectory::ProtocolType::Lachman ||
                        p.plan.type == trajectory::ProtocolType::PivotShift
                    ? "set-up"
                    : "warm-up") +
            ")";
    const bool wls = p.plan.estimator.kind == trajectory::PlannedEstimator::WindowLeastSquares;
    if (!p.leg.massIdentified) {
        r.reason = "the weighing phase cannot weigh the leg: " + p.leg.reason;
    } else if (!m.weighingStarted) {
        r.reason = "the session ended before the leg was weighed";
    } else if (wls && m.weighingSolves == 0) {
        r.reason =
            "window least squares found no full, well-conditioned window of motion while weighing";
    } else if (m.weighingLearningTicks < kWeighingWarmUpTicks) {
        r.reason = "too little motion out of the friction zone while weighing (" +
            std::to_string(m.weighingLearningTicks) + " ticks)";
    } else if (!m.haveWeighed) {
        r.reason = "the estimator gave no band while weighing";
    } else {
        const double mass = p.legMassScale.kilograms(m.weighed.thetaHat[0]);
        const double sigma = p.legMassScale.kilogramsSigma(m.weighed.sigma[0]);
        const clinical::LegMassMeasurementRule rule;
        if (!rule.measured(mass, sigma)) {
            r.reason = "the 95 % band of +-" + decimal(rule.band(sigma), 2) +
                " kg is wider than the " + decimal(rule.bandLimit(mass), 2) +
                " kg a measurement may have";
        } else {
            r.massKg = mass;
            r.sigmaKg = sigma;
        }
    }
    if (r.massKg && p.leg.massIdentified) {
        const control::LegParameterSet set = p.leg.parameters;
        int index = 1;
        for (int axis = 0; axis < 3; ++axis) {
            if (set.contains(static_cast<control::LegParameter>(axis + 1))) {
                r.centreOfMass[static_cast<std::size_t>(axis)] =
                    m.weighed.thetaHat[static_cast<std::size_t>(index)] / *r.massKg;
                ++index;
            }
        }
    }
    return r;
}

// The patient's effort in an active exercise (docs/active-exercises.md); null where the force
// along the path was never defined.
void writeEffort(json::JsonWriter& w, const clinical::EffortMetrics& e)
{
    w.key("effort");
    if (e.ticks() == 0) {
        w.null();
        return;
    }
    w.beginObject();
    w.key("ticks").value(static_cast<long long>(e.ticks()));
    w.key("mean_along_path_n").value(e.meanN());
    w.key("band_n").value(e.meanBandN());
    w.key("peak_assisting_n").value(e.peakAssistingN());
    w.key("peak_resisting_n").value(e.peakResistingN());
    w.key("work_j").value(e.workJ());
    w.key("repetitions").beginArray();
    int index = 0;
    for (const clinical::RepetitionEffort& r : e.repetitions()) {
        if (r.seen) {
            w.beginObject();
            w.key("index").value(index);
            w.key("peak_assisting_n").value(r.peakAssistingN);
            w.key("peak_resisting_n").value(r.peakResistingN);
            w.key("work_j").value(r.workJ);
            w.endObject();
        }
        ++index;
    }
    w.endArray();
    w.endObject();
}

// An isokinetic exercise's load range (docs/active-exercises.md, "Isokinetic"); null where the
// reference never ran at the set speed with the force along the path defined.
void writeIsokinetic(json::JsonWriter& w, const clinical::IsokineticMetrics& k)
{
    w.key("isokinetic");
    if (k.ticks() == 0) {
        w.null();
        return;
    }
    w.beginObject();
    w.key("set_speed_mm_s").value(k.setSpeed() * 1e3);
    w.key("load_range_ticks").value(static_cast<long long>(k.ticks()));
    w.key("load_range_s").value(k.seconds());
    w.key("mean_speed_mm_s").value(k.meanSpeed() * 1e3);
    w.key("peak_n").value(k.peakN());
    w.key("repetitions").beginArray();
    int index = 0;
    for (const clinical::IsokineticRepetition& r : k.repetitions()) {
        if (r.seen) {
            w.beginObject();
            w.key("index").value(index);
            w.key("load_range_ticks").value(static_cast<long long>(r.ticks));
            w.key("mean_speed_mm_s").value(r.meanSpeed() * 1e3);
            w.key("peak_n").value(r.peakN);
            w.key("peak_path_time_s").value(r.peakPathTimeS);
            w.key("work_j").value(r.workJ);
            w.endObject();
        }
        ++index;
    }
    w.endArray();
    w.endObject();
}

} // namespace

std::string estimatorParametersJson(
    const SessionPreparation& p, const control::ReducedModel& model, bool onDaq, ClockMode clock)
{
    const trajectory::EstimatorPlan& e = p.plan.estimator;
    json::JsonWriter w;
    w.beginObject();
    w.key("estimator").value(trajectory::plannedEstimatorName(e.kind));
    w.key("requested").value(e.requested);
    w.key("reason").value(e.reason);
    w.key("estimated_parameters").value(model.estimatedCount());
    w.key("parameter_names").beginArray();
    for (const std::string& name : model.names()) {
        w.value(name);
    }
    w.endArray();
    w.key("theta0").vector(Eigen::VectorXd(model.initialEstimate()));
    w.key("wls").beginObject();
    w.key("S").value(e.wls.windowSize);
    w.key("et").value(e.wls.errorThreshold);
    w.key("ct").value(e.wls.convergenceThreshold);
    w.key("nt").value(e.wls.conditionThreshold);
    w.key("qpt").value(e.wls.velocityThreshold);
    w.endObject();
    w.key("rls").beginObject();
    w.key("lambda").value(e.rls.forgettingFactor);
    w.key("vt").value(e.rls.varianceThreshold);
    w.key("v").value(e.rls.noiseVariance);
    w.key("sigma0").value(e.rls.initialVariance);
    w.endObject();
    w.key("leg_mass_scale").beginObject();
    w.key("offset").value(p.legMassScale.offset);
    w.key("per_kg").value(p.legMassScale.perKg);
    w.endObject();
    w.key("leg_model").beginObject();
    w.key("centre_of_mass_m").vector(p.legModel.centreOfMass);
    w.key("expected_leg_mass_kg").value(p.expectedLegMassKg);
    w.endObject();
    // What recordedEstimation() rebuilds the session's estimation from (the re-analysis).
    w.key("leg_parameters").beginArray();
    for (int i = 0; i < control::kLegParameterCount; ++i) {
        if (p.leg.parameters.contains(static_cast<control::LegParameter>(i))) {
            w.value(control::legParameterName(static_cast<control::LegParameter>(i)));
        }
    }
    w.endArray();
    w.key("weighing_end_s").value(p.weighingEnd);
    w.key("backend").value(onDaq ? "daq" : "sim");
    w.key("clock").value(clock == ClockMode::Fast ? "fast" : "realtime");
    w.endObject();
    return w.str();
}

std::string gainsJson(const control::ControlSettings& c)
{
    json::JsonWriter w;
    w.beginObject();
    w.key("kp_n_per_m").vector(c.kp);
    w.key("kd_n_s_per_m").vector(c.kd);
    w.key("force_limit_n").vector(c.forceLimit);
    w.key("gain_transition_s").value(c.gainTransitionSeconds);
    w.endObject();
    return w.str();
}

std::string summaryJson(const SummarySources& s)
{
    const SessionPreparation& p = s.preparation;
    const SessionMetrics& m = s.handler.metrics();
    const SessionProgress progress = s.handler.progress();
    json::JsonWriter w;
    w.beginObject();
    if (s.sessionId) {
        w.key("session_id").value(static_cast<long long>(*s.sessionId));
    }
    w.key("status").value(clinical::statusName(s.status));
    w.key("patient").value(p.patient.mrn);
    w.key("protocol").value(p.protocol.name);
    w.key("protocol_version").value(p.protocol.version);
    w.key("exercise").value(p.protocol.exercise);
    w.key("mode").value(p.protocol.mode);
    w.key("side").value(p.side);
    if (p.plan.guidance) {
        // Guided: what it started at and its corridor; the therapist's changes and the guidance at
        // the end (the supervisor's) follow, each change is also an event.
        const trajectory::PathGuidance& g = s.loop.supervisor().guidance();
        w.key("guidance");
        w.beginObject();
        w.key("initial_percent").value(p.plan.guidance->guidance * 100.0);
        w.key("final_percent").value(g.target() * 100.0);
        w.key("corridor_half_width_mm").value(p.plan.guidance->corridorHalfWidth * 1e3);
        w.endObject();
    }
    w.key("estimator").value(trajectory::plannedEstimatorName(p.plan.estimator.kind));
    w.key("estimator_reason").value(p.plan.estimator.reason);
    w.key("rate_hz").value(1.0 / s.periodSeconds);
    w.key("clock").value(s.realtime ? "realtime" : "fast");
    w.key("duration_s").value(progress.t);
    w.key("planned_duration_s").value(p.plan.trajectory.duration());
    w.key("path_time_s").value(progress.pathTime);
    w.key("repetitions").value(progress.completedRepetitions);
    w.key("planned_repetitions").value(s.handler.exerciseRepetitions());
    w.key("stages").beginArray();
    for (int i = 0; i < kMaxStages; ++i) {
        const StageMetrics& stage = m.stages[static_cast<std::size_t>(i)];
        if (!stage.seen) {
            continue;
        }
        w.beginObject();
        w.key("index").value(i);
        w.key("name").value(stageName(p.plan.type, i));
        w.key("t_start").value(stage.tStart);
        w.key("t_end").value(stage.tEnd);
        w.key("mae_mm").beginArray();
        for (const auto& e : stage.errorMm) {
            w.value(e.meanAbsolute());
        }
        w.endArray();
        w.endObject();
    }
    w.endArray();
    w.key("overall").beginObject();
    w.key("mae_mm").beginArray();
    for (const auto& e : m.errorMm) {
        w.value(e.meanAbsolute());
    }
    w.endArray();
    w.key("std_mm").beginArray();
    for (const auto& e : m.errorMm) {
        w.value(e.standardDeviation());
    }
    w.endArray();
    w.key("rv_control_n").beginArray();
    for (const auto& c : m.controlN) {
        w.value(c.relativeVariation());
    }
    w.endArray();
    w.key("peak_force_n").beginArray();
    for (const double f : m.peakForceN) {
        w.value(f);
    }
    w.endArray();
    w.endObject();
    // What the patient history plots (clinical.md "Trends"), read back by
    // ui/patients/session_trends.
    if (const std::optional<std::array<double, 4>> range = m.motion.rangeOfMotion()) {
        w.key("range_of_motion").beginObject();
        w.key("x_m").value((*range)[0]);
        w.key("z_m").value((*range)[1]);
        w.key("theta_rad").value((*range)[2]);
        w.key("psi_rad").value((*range)[3]);
        w.endObject();
    }
    const std::optional<double> displacement = m.motion.lachmanDisplacement();
    if (p.plan.type == trajectory::ProtocolType::Lachman && displacement) {
        w.key("lachman").beginObject();
        w.key("displacement_m").value(*displacement);
        w.endObject();
    }
    if (p.plan.mode == trajectory::ExerciseMode::Active) {
        writeEffort(w, m.effort);
    }
    if (p.plan.guidance && p.plan.guidance->isokineticSpeed > 0.0) {
        writeIsokinetic(w, m.isokinetic);
    }
    w.key("leg_mass_expected_kg").value(p.legMassKg);
    w.key("leg_parameters").beginArray();
    for (const std::string& name : s.model.estimatedNames()) {
        w.value(name);
    }
    w.endArray();
    w.key("leg_identifiability").beginObject();
    w.key("mass_identified").value(p.leg.massIdentified);
    w.key("condition").value(p.leg.condition);
    w.key("mass_sensitivity_kg_per_n").value(p.leg.massSensitivity);
    w.key("note").value(p.leg.reason);
    w.endObject();
    const LegMassReport leg = legMassReport(p, m);
    if (leg.massKg) {
        w.key("leg_mass_kg").value(*leg.massKg);
        w.key("leg_mass_sigma_kg").value(*leg.sigmaKg);
        w.key("leg_mass_band_kg").value(clinical::LegMassMeasurementRule{}.band(*leg.sigmaKg));
    } else {
        w.key("leg_mass_kg").null();
        w.key("leg_mass_sigma_kg").null();
        w.key("leg_mass_band_kg").null();
        w.key("leg_mass_reason").value(leg.reason);
    }
    w.key("leg_mass_source").value(leg.source);
    w.key("leg_com_m").beginArray();
    for (const std::optional<double>& c : leg.centreOfMass) {
        if (c) {
            w.value(*c);
        } else {
            w.null();
        }
    }
    w.endArray();
    if (m.haveLast && m.last.estimatedCount > 0) {
        w.key("leg_mass_final_estimate_kg").value(m.last.thetaHat[0]);
    }
    if (!s.onDaq) {
        w.key("twin").beginObject();
        w.key("leg_mass_kg").value(p.legMassKg);
        w.key("leg_com_m").vector(p.legCentreOfMass);
        w.endObject();
    }
    w.key("leg_mass_scale").beginObject();
    w.key("offset").value(p.legMassScale.offset);
    w.key("per_kg").value(p.legMassScale.perKg);
    w.endObject();
    const control::EstimatorCounters counters = s.loop.controller().estimator().counters();
    w.key("estimator_solves").value(static_cast<long long>(counters.solves));
    w.key("estimator_counters").beginObject();
    w.key("learning_ticks").value(static_cast<long long>(s.loop.controller().learningTicks()));
    w.key("accepted").value(static_cast<long long>(counters.accepted));
    w.key("rejected").value(static_cast<long long>(counters.rejected));
    w.key("dropped").value(static_cast<long long>(counters.dropped));
    w.key("refused").value(static_cast<long long>(counters.refused));
    w.endObject();
    w.key("final_state").value(safety::safetyStateName(progress.state));
    if (progress.state == safety::SafetyState::Fault) {
        w.key("fault").value(safety::safetyFaultName(s.loop.supervisor().fault()));
    }
    // Every fault the session latched, acknowledged or not.
    w.key("faults").beginArray();
    for (const auto& [t, name] : s.faults) {
        w.beginObject();
        w.key("t").value(t);
        w.key("fault").value(name);
        w.endObject();
    }
    w.endArray();
    w.key("alarms").beginObject();
    w.key("deadline_misses").value(static_cast<long long>(progress.missedDeadlines));
    // The stall policy this session ran under (docs/safety.md): shorter interruptions are events.
    w.key("tolerable_interruption_s").value(s.loop.supervisor().tolerableInterruption());
    w.key("worker_faults").value(static_cast<long long>(s.worker.faults()));
    w.key("samples_lost").value(static_cast<long long>(s.worker.samplesLost()));
    w.key("events_dropped").value(static_cast<long long>(s.worker.eventsDropped()));
    w.key("emergency_stop").value(progress.emergency);
    if (s.recorder != nullptr) {
        const database::RecorderStatistics r = s.recorder->statistics();
        w.key("recorder_failed_batches").value(static_cast<long long>(r.failedBatches));
        w.key("samples_unwritten").value(static_cast<long long>(r.buffered));
        w.key("recorder_alarm").value(s.recorderAlarm);
    }
    w.endObject();
    if (s.recorder != nullptr) {
        w.key("samples").value(static_cast<long long>(s.recorder->statistics().written));
    }
    w.endObject();
    return w.str();
}

} // namespace genu::session
