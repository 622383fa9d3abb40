#pragma once

#include "app/gui/signed_in_actor.hpp"
#include "core/model/robot_description.hpp"
#include "database/patient_repository.hpp"
#include "database/protocol_repository.hpp"
#include "database/session_repository.hpp"
#include "ui/services/protocol_service.hpp"

#include <functional>

namespace genu::gui {

// ProtocolService over the protocol repository (as the signed-in user), the protocol planner
// (core/trajectory/protocol_plan.hpp) and the whole-path validation (path_validation.hpp) with the
// robot description the application runs with. The patient's expected leg mass is the leg
// model's share of the body mass (core/clinical/leg_mass_model.hpp), as the session runner checks
// it; the last session's estimate is quoted beside it.
class ProtocolServiceAdapter : public ui::ProtocolService {
public:
    // robot: the description sessions run with now (the settings may change it between calls).
    ProtocolServiceAdapter(database::ProtocolRepository& protocols,
        database::PatientRepository& patients, database::SessionRepository& sessions,
        std::function<model::RobotDescription()> robot, const SignedInActor& actor);

    std::vector<clinical::ProtocolVersion> list() override;
    std::vector<clinical::ProtocolVersion> versions(const std::string& name) override;
    clinical::ProtocolVersion version(std::int64_t versionId) override;
    clinical::ProtocolVersion save(const clinical::ProtocolVersion& protocol) override;
    ui::ProtocolCheck check(
        const clinical::ProtocolVersion& protocol, std::optional<std::int64_t> patientId) override;
    bool mayEdit() const override;

private:
    database::ProtocolRepository& protocols_;
    database::PatientRepository& patients_;
    database::SessionRepository& sessions_;
    std::function<model::RobotDescription()> robot_;
    const SignedInActor& actor_;
};

} // namespace genu::gui
