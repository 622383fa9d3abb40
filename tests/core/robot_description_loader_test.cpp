#include "core/model/robot_description_loader.hpp"

#include "core/json/json_value.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/gravity_parameter_names.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace {

using namespace genu::model;

constexpr double kDeg = std::numbers::pi / 180.0;

std::string cf1Text() { return std::string(builtinRobotDescriptionJson()); }

// The CF1 text without its relevant_parameters section (the last key), for tests that append their
// own.
std::string cf1TextWithoutRelevantParameters()
{
    std::string text = cf1Text();
    text.erase(text.rfind(",\n  \"relevant_parameters\""));
    return text + "\n}\n";
}

// The CF1 text with the one occurrence of from replaced by to.
std::string mutated(const std::string& from, const std::string& to)
{
    std::string text = cf1Text();
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "not in the CF1 text: " << from;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos)
        << "more than once in the CF1 text: " << from;
    if (at != std::string::npos) {
        text.replace(at, from.size(), to);
    }
    return text;
}

// The DescriptionError of text; fails the test when it loads.
DescriptionError errorOf(const std::string& text)
{
    try {
        parseRobotDescription(text);
    } catch (const DescriptionError& e) {
        return e;
    }
    ADD_FAILURE() << "the description loaded";
    return DescriptionError("", "");
}

void expectRejected(
    const std::string& text, const std::string& keyPath, const std::string& problemPart)
{
    const DescriptionError e = errorOf(text);
    EXPECT_EQ(e.keyPath(), keyPath) << e.what();
    EXPECT_NE(e.problem().find(problemPart), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()), keyPath.empty() ? e.problem() : keyPath + ": " + e.problem());
}

TEST(RobotDescriptionLoader, BuiltinCf1HasRobotModelGeometry)
{
    const RobotDescription d = defaultRobotDescription();
    EXPECT_EQ(d.configuration, "CF1");
    EXPECT_FALSE(d.name.empty());
    const Geometry& g = d.geometry;
    EXPECT_NEAR((g.baseJoints[0] - Eigen::Vector3d(-0.4, 0.0, 0.0)).norm(), 0.0, 1e-4);
    EXPECT_NEAR((g.baseJoints[1] - Eigen::Vector3d(0.0, 0.4, 0.0)).norm(), 0.0, 1e-4);
    EXPECT_NEAR((g.baseJoints[2] - Eigen::Vector3d(0.2828, -0.2828, 0.0)).norm(), 0.0, 1e-4);
    EXPECT_DOUBLE_EQ(g.centralOffset, 0.15);
    EXPECT_NEAR((g.platformJoints[0] - Eigen::Vector3d(-0.3, 0.0, 0.0)).norm(), 0.0, 1e-4);
    EXPECT_NEAR((g.platformJoints[1] - Eigen::Vector3d(0.1928, 0.2298, 0.0)).norm(), 0.0, 1e-4);
    EXPECT_NEAR((g.platformJoints[2] - Eigen::Vector3d(0.0, -0.3, 0.0)).norm(), 0.0, 1e-4);
    EXPECT_NEAR(d.geometryParameters.alpha2, 0.872664, 1e-6); // the lab's radians
    EXPECT_NEAR(d.geometryParameters.beta3, 0.785398, 1e-6);
}

TEST(RobotDescriptionLoader, BuiltinCf1HasRobotModelInertialData)
{
    const RobotDescription d = defaultRobotDescription();
    const auto body = [&](Body b) -> const InertialBody& {
        return d.bodies[static_cast<std::size_t>(b)];
    };
    EXPECT_DOUBLE_EQ(body(Body::Cylinder1).mass, 8.57287);
    EXPECT_DOUBLE_EQ(body(Body::Cylinder1).centreOfMass.x(), -0.03389);
    EXPECT_DOUBLE_EQ(body(Body::Cylinder2).centreOfMass.x(), 0.03389);
    EXPECT_DOUBLE_EQ(body(Body::CentralCylinder).mass, 8.81275);
    EXPECT_DOUBLE_EQ(body(Body::CentralRod).centreOfMass.y(), 0.15148);
    EXPECT_DOUBLE_EQ(body(Body::Platform).mass, 9.82033);
    // Inertia order Ixx Ixy Ixz Iyy Iyz Izz, stored symmetric.
    const Eigen::Matrix3d& i = body(Body::Platform).inertia;
    EXPECT_DOUBLE_EQ(i(0, 1), 0.01131);
    EXPECT_DOUBLE_EQ(i(1, 0), 0.01131);
    EXPECT_DOUBLE_EQ(i(0, 2), 0.00083);
    EXPECT_DOUBLE_EQ(i(2, 1), -0.00038);
    EXPECT_DOUBLE_EQ(i(2, 2), 0.47887);
    const double moving = body(Body::Rod1).mass + body(Body::Rod2).mass + body(Body::Rod3).mass +
        body(Body::CentralRod).mass + body(Body::Platform).mass;
    EXPECT_NEAR(moving, 14.14, 0.005);
}

TEST(RobotDescriptionLoader, BuiltinCf1HasRobotModelLimitsAndDrives)
{
    const RobotDescription d = defaultRobotDescription();
    EXPECT_DOUBLE_EQ(d.limits.strokes[0].min, 0.6537);
    EXPECT_DOUBLE_EQ(d.limits.strokes[0].max, 0.9337);
    EXPECT_DOUBLE_EQ(d.limits.strokes[2].min, 0.6502);
    EXPECT_DOUBLE_EQ(d.limits.strokes[3].min, 0.549);
    EXPECT_DOUBLE_EQ(d.limits.strokes[3].max, 0.829);
    EXPECT_DOUBLE_EQ(d.limits.determinantMin, 0.015);
    EXPECT_NEAR(d.limits.otsAngleMin, 2.0 * kDeg, 1e-15);
    EXPECT_NEAR(d.limits.sphericalConeMax, 38.0 * kDeg, 1e-15);
    EXPECT_NEAR(d.limits.centralUJointMax, std::numbers::pi / 2, 1e-15);
    EXPECT_DOUBLE_EQ(d.drives[0].forcePerVolt, 28.4628);
    EXPECT_DOUBLE_EQ(d.drives[3].forcePerVolt, 246.6779);
    EXPECT_DOUBLE_EQ(d.drives[3].metresPerCount, 2.3077e-6);
    EXPECT_EQ(d.drives[1].dacBits, 12);
    EXPECT_DOUBLE_EQ(d.friction[3].viscous, 1500.0);
    EXPECT_DOUBLE_EQ(d.paperGains.kp[3], 65000.0);
    EXPECT_DOUBLE_EQ(d.labGains.kd[3], 17927.45);
    EXPECT_DOUBLE_EQ(d.homePose[1], 0.70);
    EXPECT_EQ(d.relevantParameters.size(), 8u);
    ASSERT_EQ(d.proposed.size(), 7u);
    EXPECT_EQ(d.proposed[1].keyPath, "/drives/*/reflected_inertia_kg");
}

TEST(RobotDescriptionLoader, RoundTripsThroughJson)
{
    const RobotDescription d = defaultRobotDescription();
    const std::string text = robotDescriptionToJson(d);
    const RobotDescription back = parseRobotDescription(text);
    EXPECT_TRUE(back == d) << text;
    EXPECT_EQ(robotDescriptionToJson(back), text);
    // Degrees are written as the file had them, not as a long conversion artefact.
    EXPECT_NE(text.find("\"alpha2_deg\": 50,"), std::string::npos) << text;
}

TEST(RobotDescriptionLoader, WritesTheBuiltinFileBackKeyForKey)
{
    // Same keys in the same order with the same numbers: only the layout may differ.
    EXPECT_EQ(genu::json::parse(robotDescriptionToJson(defaultRobotDescription())),
        genu::json::parse(builtinRobotDescriptionJson()));
}

TEST(RobotDescriptionLoader, RoundTripsEveryField)
{
    RobotDescription d = defaultRobotDescription();
    // Angles as the loader makes them from degrees (exact round trip needs radians that came from
    // degrees).
    d.geometryParameters.alpha2 = 7.123456789 * kDeg;
    d.geometryParameters.beta3 = -30.0 * kDeg;
    d.geometry = geometryFromParameters(d.geometryParameters);
    d.limits.otsAngleMin = 1.75 * kDeg;
    d.drives[2].dacBits = 16;
    d.homePose = {0.01, 0.7, -0.05, 1.0 / 3.0};
    d.source = "tab\t \"quotes\" \xE2\x82\xAC";
    d.proposed.push_back({"/bodies/*/mass_kg", "a test"});
    RelevantParameter r;
    r.name = "m_moving";
    r.leading = gravityParameterIndex("m_m");
    r.terms = {{gravityParameterIndex("m_m"), 1.0}, {gravityParameterIndex("m42"), 1.0},
        {gravityParameterIndex("mz12"), -0.1}};
    r.hasIdentifiedValue = true;
    r.identifiedValue = 15.6;
    d.relevantParameters.push_back(r);
    RelevantParameter s;
    s.name = "mx_m";
    s.leading = gravityParameterIndex("mx_m");
    s.terms = {{s.leading, 1.0}};
    d.relevantParameters.push_back(s);
    const RobotDescription back = parseRobotDescription(robotDescriptionToJson(d));
    EXPECT_TRUE(back == d) << robotDescriptionToJson(d);
    EXPECT_FALSE(back == defaultRobotDescription());
}

TEST(RobotDescriptionLoader, ReadsRelevantParameters)
{
    const std::string section = R"(,
  "relevant_parameters": [
    {"name": "moving mass", "leading": "m_m", "terms": [{"parameter": "m_m", "coefficient": 1}, {"parameter": "m42", "coefficient": 1}], "value": 15.6},
    {"name": "mx_m", "leading": "mx_m", "terms": [{"parameter": "mx_m", "coefficient": 1.0}]}
  ]
})";
    std::string text = cf1TextWithoutRelevantParameters();
    text.replace(text.rfind('}'), 1, section);
    const RobotDescription d = parseRobotDescription(text);
    ASSERT_EQ(d.relevantParameters.size(), 2u);
    const RelevantParameter& r = d.relevantParameters[0];
    EXPECT_EQ(r.name, "moving mass");
    EXPECT_EQ(r.leading, 32);
    ASSERT_EQ(r.terms.size(), 2u);
    EXPECT_EQ(r.terms[1].parameter, 28);
    EXPECT_EQ(r.terms[1].coefficient, 1.0);
    EXPECT_TRUE(r.hasIdentifiedValue);
    EXPECT_EQ(r.identifiedValue, 15.6);
    EXPECT_FALSE(d.relevantParameters[1].hasIdentifiedValue);
}

// ---- one test per kind of bad description; each names the key path ----

TEST(RobotDescriptionLoader, RejectsMissingKey)
{
    expectRejected(mutated("\"beta3_deg\": 45.0,", ""), "/geometry/beta3_deg", "missing key");
    expectRejected(
        mutated("\"home_pose\": [0.0, 0.70, 0.0, 0.0],", ""), "/home_pose", "missing key");
    expectRejected(mutated(", \"dac_bits\": 12 },\n    { \"force_per_volt_n\": 246.6779",
                       " },\n    { \"force_per_volt_n\": 246.6779"),
        "/drives/2/dac_bits", "missing key");
}

TEST(RobotDescriptionLoader, RejectsNaNWithLineAndColumn)
{
    const std::string text = mutated("\"mass_kg\": 1.73524", "\"mass_kg\": NaN");
    const DescriptionError e = errorOf(text);
    EXPECT_EQ(e.keyPath(), "/bodies/42/mass_kg") << e.what();
    EXPECT_NE(e.problem().find("NaN"), std::string::npos) << e.what();
    const std::size_t at = text.find("NaN");
    const int line = 1 +
        static_cast<int>(
            std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    EXPECT_EQ(e.line(), line);
    EXPECT_EQ(e.column(), static_cast<int>(at - text.rfind('\n', at)));
}

TEST(RobotDescriptionLoader, RejectsNonFiniteNumber)
{
    expectRejected(mutated("\"mass_kg\": 1.73524", "\"mass_kg\": 1e999"), "/bodies/42/mass_kg",
        "non-finite number inf");
    expectRejected(mutated("\"determinant_min\": 0.015", "\"determinant_min\": -2e400"),
        "/limits/determinant_min", "non-finite");
}

TEST(RobotDescriptionLoader, RejectsNegativeMass)
{
    const DescriptionError e = errorOf(mutated("\"mass_kg\": 1.73524", "\"mass_kg\": -1"));
    EXPECT_STREQ(e.what(), "/bodies/42/mass_kg: negative mass -1");
    // Where the value is in the file, so that the CLI can name file, line and column.
    const std::string text = mutated("\"mass_kg\": 1.73524", "\"mass_kg\": -1");
    const std::size_t at = text.find("\"mass_kg\": -1") + std::string("\"mass_kg\": ").size();
    EXPECT_EQ(e.line(),
        1 +
            static_cast<int>(
                std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')));
    EXPECT_EQ(e.column(), static_cast<int>(at - text.rfind('\n', at)));
}

TEST(RobotDescriptionLoader, AcceptsZeroMass)
{
    const RobotDescription d =
        parseRobotDescription(mutated("\"mass_kg\": 1.73524", "\"mass_kg\": 0"));
    EXPECT_EQ(d.bodies[static_cast<std::size_t>(Body::CentralRod)].mass, 0.0);
}

TEST(RobotDescriptionLoader, RejectsInvertedStroke)
{
    expectRejected(mutated("[0.6474, 0.9274]", "[0.9274, 0.6474]"), "/limits/strokes_m/1",
        "inverted stroke: min 0.9274 >= max 0.6474");
    expectRejected(
        mutated("[0.549, 0.829]", "[0.829, 0.829]"), "/limits/strokes_m/3", "inverted stroke");
    expectRejected(
        mutated("[0.549, 0.829]", "[-0.5, 0.829]"), "/limits/strokes_m/3/0", "must be positive");
}

TEST(RobotDescriptionLoader, RejectsUnknownKeyAnywhere)
{
    expectRejected(
        mutated("\"central_offset_m\": 0.15,", "\"central_offset_m\": 0.15, \"colour\": \"red\","),
        "/geometry/colour", "unknown key");
    expectRejected(mutated("\"format_version\": 1,", "\"format_version\": 1, \"extra\": {},"),
        "/extra", "unknown key");
    expectRejected(mutated("\"mass_kg\": 1.73524,", "\"mass_kg\": 1.73524, \"mass\": 1,"),
        "/bodies/42/mass", "unknown key");
    expectRejected(mutated("\"coulomb_n\": 100.0,", "\"coulomb_n\": 100.0, \"stiction_n\": 1,"),
        "/friction/3/stiction_n", "unknown key");
    expectRejected(mutated("\"lab\":", "\"lab2\":"), "/gains/lab2", "unknown key");
    expectRejected(mutated("\"42\": {", "\"43\": {"), "/bodies/43", "unknown key");
}

TEST(RobotDescriptionLoader, RejectsWrongType)
{
    expectRejected(mutated("\"central_offset_m\": 0.15", "\"central_offset_m\": \"0.15\""),
        "/geometry/central_offset_m", "expected a number, found a string");
    expectRejected(mutated("\"configuration\": \"CF1\"", "\"configuration\": 1"), "/configuration",
        "expected a string, found a number");
    expectRejected(mutated("\"home_pose\": [0.0, 0.70, 0.0, 0.0]", "\"home_pose\": {}"),
        "/home_pose", "expected an array, found an object");
    expectRejected(mutated("\"saturation_v\": 5.0, \"metres_per_count\": 2.3077e-6",
                       "\"saturation_v\": null, \"metres_per_count\": 2.3077e-6"),
        "/drives/3/saturation_v", "expected a number, found a null");
    expectRejected(mutated("\"dac_bits\": 12 }\n", "\"dac_bits\": 12.5 }\n"), "/drives/3/dac_bits",
        "expected an integer");
}

TEST(RobotDescriptionLoader, RejectsBadProposedPath)
{
    expectRejected(mutated("\"/drives/*/reflected_inertia_kg\"", "\"/drives/*/reflected_inertia\""),
        "/proposed/~1drives~1*~1reflected_inertia", "names no value");
    expectRejected(
        mutated("\"/friction\"", "\"/friction/4\""), "/proposed/~1friction~14", "names no value");
    expectRejected(
        mutated("\"/friction\"", "\"/friction/01\""), "/proposed/~1friction~101", "names no value");
    expectRejected(
        mutated("\"/friction\"", "\"friction\""), "/proposed/friction", "starting with '/'");
    expectRejected(mutated("\"/home_pose\"", "\"/home_pose/0/x\""), "/proposed/~1home_pose~10~1x",
        "names no value");
}

TEST(RobotDescriptionLoader, AcceptsProposedPathsToElementsAndMembers)
{
    const RobotDescription d = parseRobotDescription(mutated("\"/friction\"",
        "\"/bodies/*/com_m/2\": \"x\", \"/limits/strokes_m/3/1\": \"y\", \"/friction\""));
    ASSERT_EQ(d.proposed.size(), 9u);
    EXPECT_EQ(d.proposed[3].keyPath, "/bodies/*/com_m/2");
}

TEST(RobotDescriptionLoader, RejectsWrongArrayLength)
{
    expectRejected(mutated("\"base_radius_m\": [0.4, 0.4, 0.4]", "\"base_radius_m\": [0.4, 0.4]"),
        "/geometry/base_radius_m", "expected 3 elements, found 2");
    expectRejected(mutated("\"speed_max_m_s\": [0.1, 0.1, 0.1, 0.1]",
                       "\"speed_max_m_s\": [0.1, 0.1, 0.1, 0.1, 0.1]"),
        "/limits/speed_max_m_s", "expected 4 elements, found 5");
    expectRejected(mutated("[0.6502, 0.9302]", "[0.6502]"), "/limits/strokes_m/2",
        "expected 2 elements, found 1");
    expectRejected(
        mutated("\"inertia_kg_m2\": [0.03115,  0.0,      0.0,     0.00056,  0.0,     0.03091]",
            "\"inertia_kg_m2\": [0.03115, 0.00056, 0.03091]"),
        "/bodies/42/inertia_kg_m2", "expected 6 elements, found 3");
}

TEST(RobotDescriptionLoader, RejectsUnsupportedFormat)
{
    expectRejected(mutated("\"format_version\": 1", "\"format_version\": 2"), "/format_version",
        "unsupported format version 2");
    expectRejected(mutated("\"genu-robot-description\"", "\"urdf\""), "/format",
        "unsupported format \"urdf\"");
    expectRejected("[]", "", "expected an object, found an array");
}

TEST(RobotDescriptionLoader, RejectsInertiaNotPositiveSemiDefinite)
{
    expectRejected(mutated("[0.26398,  0.01131,  0.00083, 0.21707, -0.00038, 0.47887]",
                       "[0.26398,  0.3,  0.00083, 0.21707, -0.00038, 0.47887]"),
        "/bodies/m/inertia_kg_m2", "not positive semi-definite");
    expectRejected(mutated("[0.09592,  0.00044,  0.00021, 0.08853, -0.00208, 0.01168]",
                       "[-0.09592,  0.00044,  0.00021, 0.08853, -0.00208, 0.01168]"),
        "/bodies/41/inertia_kg_m2", "not positive semi-definite");
}

TEST(RobotDescriptionLoader, RejectsInertiaViolatingTriangleInequality)
{
    expectRejected(mutated("[0.09592,  0.00044,  0.00021, 0.08853, -0.00208, 0.01168]",
                       "[0.01,  0.0,  0.0, 0.01, 0.0, 0.05]"),
        "/bodies/41/inertia_kg_m2", "triangle inequality");
}

TEST(RobotDescriptionLoader, AcceptsThinRodInertiaAtTheTriangleBound)
{
    // The lab's second prototype (5P) publishes its central rod as [0.0070, 0, 0, 0.0000, 0,
    // 0.0070].
    const RobotDescription d =
        parseRobotDescription(mutated("[0.03115,  0.0,      0.0,     0.00056,  0.0,     0.03091]",
            "[0.0070, 0, 0, 0.0000, 0, 0.0070]"));
    EXPECT_EQ(d.bodies[static_cast<std::size_t>(Body::CentralRod)].inertia(1, 1), 0.0);
}

TEST(RobotDescriptionLoader, RejectsNonPositiveThresholdsAndScalings)
{
    expectRejected(mutated("\"determinant_min\": 0.015", "\"determinant_min\": 0"),
        "/limits/determinant_min", "must be positive");
    expectRejected(mutated("\"ots_angle_min_deg\": 2.0", "\"ots_angle_min_deg\": 90"),
        "/limits/ots_angle_min_deg", "must be in (0, 90)");
    expectRejected(mutated("\"spherical_cone_deg\": 38.0", "\"spherical_cone_deg\": -38"),
        "/limits/spherical_cone_deg", "must be in (0, 180]");
    expectRejected(mutated("\"force_per_volt_n\": 246.6779", "\"force_per_volt_n\": -246.6779"),
        "/drives/3/force_per_volt_n", "must be positive");
    expectRejected(mutated("\"metres_per_count\": 2.3077e-6", "\"metres_per_count\": 0.0"),
        "/drives/3/metres_per_count", "must be positive");
    expectRejected(mutated("\"reflected_inertia_kg\": 500.0", "\"reflected_inertia_kg\": -1"),
        "/drives/3/reflected_inertia_kg", "must not be negative");
    expectRejected(mutated("\"coulomb_n\": 100.0", "\"coulomb_n\": -100.0"),
        "/friction/3/coulomb_n", "must not be negative");
    expectRejected(mutated("\"kd_n_s_per_m\": [109.75", "\"kd_n_s_per_m\": [-109.75"),
        "/gains/lab/kd_n_s_per_m/0", "must not be negative");
    expectRejected(
        mutated("\"platform_radius_m\": [0.3, 0.3, 0.3]", "\"platform_radius_m\": [0.3, 0, 0.3]"),
        "/geometry/platform_radius_m/1", "must be positive");
}

TEST(RobotDescriptionLoader, RejectsBadRelevantParameters)
{
    const auto withSection = [](const std::string& section) {
        std::string text = cf1TextWithoutRelevantParameters();
        text.replace(text.rfind('}'), 1, ",\n  \"relevant_parameters\": " + section + "\n}");
        return text;
    };
    expectRejected(
        withSection(
            R"([{"name": "a", "leading": "mm", "terms": [{"parameter": "m_m", "coefficient": 1}]}])"),
        "/relevant_parameters/0/leading", "unknown gravitational parameter \"mm\"");
    expectRejected(
        withSection(
            R"([{"name": "a", "leading": "m_m", "terms": [{"parameter": "m42", "coefficient": 1}]}])"),
        "/relevant_parameters/0/leading", "not one of the terms");
    expectRejected(
        withSection(
            R"([{"name": "a", "leading": "m_m", "terms": [{"parameter": "m_m", "coefficient": 1}, {"parameter": "m_m", "coefficient": 2}]}])"),
        "/relevant_parameters/0/terms/1/parameter", "appears twice");
    expectRejected(withSection(R"([{"name": "a", "leading": "m_m", "terms": []}])"),
        "/relevant_parameters/0/terms", "at least one term");
    expectRejected(
        withSection(
            R"([{"name": "a", "leading": "m_m", "terms": [{"parameter": "m_m", "coefficient": 1}], "value": "1"}])"),
        "/relevant_parameters/0/value", "expected a number");
    expectRejected(
        withSection(
            R"([{"name": "a", "leading": "m_m", "terms": [{"parameter": "m_m", "coefficient": 1}]},
                                   {"name": "a", "leading": "m42", "terms": [{"parameter": "m42", "coefficient": 1}]}])"),
        "/relevant_parameters/1/name", "defined twice");
    expectRejected(
        withSection(
            R"([{"name": "a", "leading": "m_m", "terms": [{"parameter": "m_m", "coef": 1}]}])"),
        "/relevant_parameters/0/terms/0/coef", "unknown key");
}

TEST(RobotDescriptionLoader, RejectsInvalidJsonWithLineAndColumn)
{
    const std::string text = mutated("\"alpha3_deg\": 90.0\n", "\"alpha3_deg\": 90.0,\n");
    const DescriptionError e = errorOf(text);
    EXPECT_NE(e.problem().find("trailing comma"), std::string::npos) << e.what();
    EXPECT_EQ(e.keyPath(), "/geometry");
    EXPECT_GT(e.line(), 1);
    EXPECT_GT(e.column(), 0);
    expectRejected(mutated("\"beta2_deg\": 90.0,", "\"beta2_deg\": 90.0, \"beta2_deg\": 80.0,"),
        "/geometry", "duplicate key \"beta2_deg\"");
}

// ---- the lab's nine mounting configurations (Lab-Robotica-UPV/pr_4dof, config_params.yaml) ----

struct LabConfiguration {
    const char* name;
    double rb, d4, beta2Deg, beta3Deg, rp, alpha2Deg, alpha3Deg;
    double beta2Rad, alpha3Rad; // as the lab writes them, rounded to 1e-6 (CF8's beta2 to 1e-5)
};

class RobotDescriptionLoaderConfigurations : public ::testing::TestWithParam<LabConfiguration> { };

TEST_P(RobotDescriptionLoaderConfigurations, LoadsAnotherParameterVector)
{
    const LabConfiguration& c = GetParam();
    std::string text = cf1Text();
    const std::size_t begin = text.find("\"geometry\": {");
    const std::size_t end = text.find('}', begin);
    ASSERT_NE(begin, std::string::npos);
    const std::string rb = std::to_string(c.rb);
    const std::string rp = std::to_string(c.rp);
    const std::string geometry = "\"geometry\": {\"base_radius_m\": [" + rb + ", " + rb + ", " +
        rb + "], \"central_offset_m\": " + std::to_string(c.d4) +
        ", \"beta2_deg\": " + std::to_string(c.beta2Deg) +
        ", \"beta3_deg\": " + std::to_string(c.beta3Deg) + ", \"platform_radius_m\": [" + rp +
        ", " + rp + ", " + rp + "], \"alpha2_deg\": " + std::to_string(c.alpha2Deg) +
        ", \"alpha3_deg\": " + std::to_string(c.alpha3Deg) + "}";
    text.replace(begin, end + 1 - begin, geometry);
    text.replace(text.find("\"CF1\""), 5, std::string("\"") + c.name + "\"");

    const RobotDescription d = parseRobotDescription(text);
    EXPECT_EQ(d.configuration, c.name);
    EXPECT_NEAR(d.geometryParameters.beta2, c.beta2Rad, 1e-5);
    EXPECT_NEAR(d.geometryParameters.alpha3, c.alpha3Rad, 1e-5);
    const Geometry& g = d.geometry;
    EXPECT_NEAR(g.baseJoints[0].x(), -c.rb, 1e-12);
    EXPECT_NEAR(g.baseJoints[1].x(), c.rb * std::cos(c.beta2Deg * kDeg), 1e-12);
    EXPECT_NEAR(g.baseJoints[1].y(), c.rb * std::sin(c.beta2Deg * kDeg), 1e-12);
    EXPECT_NEAR(g.baseJoints[2].y(), -c.rb * std::sin(c.beta3Deg * kDeg), 1e-12);
    EXPECT_NEAR(g.centralOffset, c.d4, 1e-12);
    EXPECT_NEAR(g.platformJoints[1].x(), c.rp * std::cos(c.alpha2Deg * kDeg), 1e-12);
    EXPECT_NEAR(g.platformJoints[2].y(), -c.rp * std::sin(c.alpha3Deg * kDeg), 1e-12);
    EXPECT_TRUE(parseRobotDescription(robotDescriptionToJson(d)) == d);
}

INSTANTIATE_TEST_SUITE_P(Lab, RobotDescriptionLoaderConfigurations,
    ::testing::Values(LabConfiguration{"CF0", 0.4, 0.0, 50, 40, 0.2, 30, 40, 0.872664, 0.698131},
        LabConfiguration{"CF1", 0.4, 0.15, 90, 45, 0.3, 50, 90, 1.570796, 1.570796},
        LabConfiguration{"CF2", 0.4, 0.15, 90, 45, 0.25, 5, 90, 1.570796, 1.570796},
        LabConfiguration{"CF3", 0.3, 0.0, 5, 90, 0.2, 70, 30, 0.087266, 0.523598},
        LabConfiguration{"CF4", 0.4, 0.15, 90, 5, 0.15, 45, 90, 1.570796, 1.570796},
        LabConfiguration{"CF5", 0.3, 0.15, 50, 90, 0.15, 90, 45, 0.872664, 0.785398},
        LabConfiguration{"CF6", 0.25, 0.15, 5, 90, 0.15, 80, 75, 0.087266, 1.308996},
        LabConfiguration{"CF7", 0.35, 0.15, 90, 25, 0.2, 60, 90, 1.570796, 1.570796},
        LabConfiguration{"CF8", 0.35, 0.15, 35, 30, 0.15, 5, 90, 0.61086, 1.570796}),
    [](const ::testing::TestParamInfo<LabConfiguration>& p) { return std::string(p.param.name); });

} // namespace
