#include "app/session/recorded_estimation.hpp"

#include "core/clinical/leg_mass_model.hpp"
#include "core/control/leg_identifiability.hpp"
#include "core/json/json_value.hpp"

#include <algorithm>

namespace genu::session {

RecordedEstimation recordedEstimation(
    const clinical::SessionRecord& session, const model::RobotDescription& robot)
{
    const auto legacy = [&](int ep) {
        return RecordedEstimation{control::ReducedModel::fromDescription(
                                      robot, std::clamp(ep, 1, control::kMaxRelevantParameters)),
            model::InertialBody{}};
    };
    json::Value v;
    try {
        v = json::parse(session.estimatorParameters);
    } catch (const json::ParseError&) {
        return legacy(1);
    }
    const json::Value* count = v.find("estimated_parameters");
    const int ep = count != nullptr && count->isNumber() ? static_cast<int>(count->asNumber()) : 1;
    const json::Value* names = v.find("leg_parameters");
    const json::Value* legModel = v.find("leg_model");
    if (names == nullptr || !names->isArray() || legModel == nullptr) {
        return legacy(ep);
    }
    control::LegParameterSet set;
    for (const json::Value& name : names->asArray()) {
        for (int i = 0; i < control::kLegParameterCount; ++i) {
            const auto p = static_cast<control::LegParameter>(i);
            if (name.isString() && name.asString() == control::legParameterName(p)) {
                set = set.with(p);
            }
        }
    }
    clinical::LegModel leg;
    double expected = 0.0;
    if (const json::Value* c = legModel->find("centre_of_mass_m");
        c != nullptr && c->isArray() && c->asArray().size() == 3) {
        for (Eigen::Index k = 0; k < 3; ++k) {
            const json::Value& x = c->asArray()[static_cast<std::size_t>(k)];
            leg.centreOfMass[k] = x.isNumber() ? x.asNumber() : leg.centreOfMass[k];
        }
    }
    if (const json::Value* m = legModel->find("expected_leg_mass_kg");
        m != nullptr && m->isNumber()) {
        expected = m->asNumber();
    }
    control::LegLoad prior;
    prior.mass = expected;
    prior.centreOfMass = leg.centreOfMass;
    return RecordedEstimation{
        control::ReducedModel::forLeg(robot, set, prior), clinical::legBody(leg, expected)};
}

clinical::LegMassScale recordedLegMassScale(const clinical::SessionRecord& session)
{
    clinical::LegMassScale scale;
    try {
        const json::Value v = json::parse(session.estimatorParameters);
        const json::Value* s = v.find("leg_mass_scale");
        if (s == nullptr) {
            return scale;
        }
        const json::Value* offset = s->find("offset");
        const json::Value* perKg = s->find("per_kg");
        if (offset != nullptr && offset->isNumber() && perKg != nullptr && perKg->isNumber() &&
            perKg->asNumber() != 0.0) {
            scale.offset = offset->asNumber();
            scale.perKg = perKg->asNumber();
        }
    } catch (const json::ParseError&) {
        return scale;
    }
    return scale;
}

} // namespace genu::session
