// The shipped protocol templates (resources/protocols/, installed by `db init`) must run on the
// built-in CF1 robot for every adult a clinic sees: each one is validated the way the session
// runner validates it (leg mass from the body mass, the leg model's centre of mass, the default
// validation options), and again with a margin so that a template does not pass by a hair.

#include "core/clinical/leg_mass_model.hpp"
#include "core/json/json_value.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/robot_description_loader.hpp"
#include "core/trajectory/path_validation.hpp"
#include "core/trajectory/protocol_plan.hpp"

#include "tests/support/shipped_protocols.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using namespace genu::trajectory;
namespace json = genu::json;
namespace clinical = genu::clinical;
namespace model = genu::model;

// Body masses (kg) of the patients the templates must serve: a light and a heavy adult and the
// reference adult the runner assumes without a recorded body mass.
const std::vector<double> kBodyMasses = {40.0, 70.0, 120.0};

using genu::test::shippedProtocols;
using Template = genu::test::ShippedProtocol;

model::RobotDescription cf1()
{
    return model::parseRobotDescription(model::builtinRobotDescriptionJson());
}

// What the session runner passes to validatePath for a patient of bodyMassKg.
ValidationOptions runnerOptions(double bodyMassKg)
{
    const clinical::LegModel leg;
    ValidationOptions options;
    options.legMass = clinical::expectedLegMass(leg, bodyMassKg);
    options.legCentreOfMass = leg.centreOfMass;
    return options;
}

TEST(ProtocolTemplates, EveryShippedTemplateValidatesOnCf1ForPatientsOf40To120Kg)
{
    const model::RobotDescription robot = cf1();
    const std::vector<Template> templates = shippedProtocols();
    ASSERT_EQ(templates.size(), 10u);
    for (const Template& t : templates) {
        const ProtocolPlan plan = planProtocol(t.version);
        for (const double bodyMass : kBodyMasses) {
            SCOPED_TRACE(t.file + " for " + std::to_string(bodyMass) + " kg");
            const ValidationResult result =
                validatePath(robot, plan.trajectory, runnerOptions(bodyMass));
            EXPECT_TRUE(result.ok) << result.reason;
        }
    }
}

TEST(ProtocolTemplates, EveryShippedTemplateKeepsAMarginToTheSingularityAndTheDrivesOnCf1)
{
    // A quarter more than the OTS threshold (2.5 deg for CF1's 2 deg) along the whole path, and the
    // expected forces a tenth below the share of the saturation the runner allows.
    model::RobotDescription robot = cf1();
    robot.limits.otsAngleMin *= 1.25;
    const std::vector<Template> templates = shippedProtocols();
    ASSERT_EQ(templates.size(), 10u);
    for (const Template& t : templates) {
        const ProtocolPlan plan = planProtocol(t.version);
        for (const double bodyMass : kBodyMasses) {
            SCOPED_TRACE(t.file + " for " + std::to_string(bodyMass) + " kg");
            ValidationOptions options = runnerOptions(bodyMass);
            options.forceShare *= 0.9;
            const ValidationResult result = validatePath(robot, plan.trajectory, options);
            EXPECT_TRUE(result.ok) << result.reason;
        }
    }
}

TEST(ProtocolTemplates,
    ShippedPivotShiftStaysPartialWithInternalRotationOffsetAndFlexionFromExtension)
{
    const std::vector<Template> templates = shippedProtocols();
    const auto pivot = std::find_if(templates.begin(), templates.end(),
        [](const Template& t) { return t.version.exercise == "pivot-shift"; });
    ASSERT_NE(pivot, templates.end());
    const ProtocolPlan plan = planProtocol(pivot->version);
    const auto& p = std::get<PivotShiftParameters>(plan.parameters);
    EXPECT_GT(p.internalRotation, 0.0);
    EXPECT_GT(p.anteriorOffset, 0.0);
    EXPECT_DOUBLE_EQ(p.flexionStart, 0.0);
    EXPECT_GT(p.flexionEnd, p.flexionStart);
}

} // namespace
