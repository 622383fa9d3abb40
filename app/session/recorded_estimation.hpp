#pragma once

// What a recorded session's estimator parameters say, read back for the review's re-analysis and
// its leg-mass plot (app/session/session_record_json.cpp writes them).

#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/session_record.hpp"
#include "core/control/reduced_model.hpp"
#include "core/model/robot_description.hpp"

namespace genu::session {

// What a recorded session estimated, from its estimator parameters: the reduced model (the leg's
// parameters it estimated, from its prior; a session recorded before the leg model, the first EP
// relevant parameters) and the prior leg its dynamic model carried. For the re-analysis.
struct RecordedEstimation {
    control::ReducedModel model;
    model::InertialBody leg;
};
RecordedEstimation recordedEstimation(
    const clinical::SessionRecord& session, const model::RobotDescription& robot);

// The leg-mass scale a session recorded (its estimator parameters' "leg_mass_scale"); the default
// scale (offset 0, 1 per kg) for a session recorded without one.
clinical::LegMassScale recordedLegMassScale(const clinical::SessionRecord& session);

} // namespace genu::session
