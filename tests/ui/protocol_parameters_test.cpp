// How the protocol pages list, read and change the members of a parameters object
// (ui/protocols/protocol_parameters.hpp).
#include "core/json/json_value.hpp"
#include "core/json/json_writer.hpp"
#include "ui/protocols/protocol_parameters.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace genu::ui {
namespace {

std::vector<std::string> pathsOf(const std::vector<ParameterField>& fields)
{
    std::vector<std::string> paths;
    for (const ParameterField& f : fields) {
        paths.push_back(f.path.join(QLatin1Char('/')).toStdString());
    }
    return paths;
}

TEST(ProtocolParameters, FieldsComeInTheTablesOrderAndTheOthersSortedLast)
{
    // In the stored (sorted) order and in another: the clinician sees the same list.
    for (const char* text : {
             R"({"amplitude": {"psi_rad": 0.1, "x_m": 0.07, "z_m": 0.04},
                 "centre_pose": {"theta_rad": 0.2, "x_m": 0.05, "z_m": 0.72},
                 "estimator_parameters": {"rls": {"lambda": 0.999}, "wls": {"S": 400, "et": 0.001}},
                 "gains": {"kp": 3, "kd": 1}, "hold_at_ends_s": 1.0, "linear_speed_m_s": 0.02,
                 "max_linear_speed_without_confirmation_m_s": 0.02, "repetitions": 6,
                 "zeta": 1, "alpha": 2, "list": [1, 2], "name": "x", "flag": true})",
             R"({"zeta": 1, "repetitions": 6, "alpha": 2, "linear_speed_m_s": 0.02,
                 "gains": {"kd": 1, "kp": 3}, "hold_at_ends_s": 1.0, "name": "x",
                 "max_linear_speed_without_confirmation_m_s": 0.02, "flag": true,
                 "estimator_parameters": {"wls": {"et": 0.001, "S": 400}, "rls": {"lambda": 0.999}},
                 "centre_pose": {"z_m": 0.72, "x_m": 0.05, "theta_rad": 0.2}, "list": [1, 2],
                 "amplitude": {"z_m": 0.04, "x_m": 0.07, "psi_rad": 0.1}})"}) {
        const json::Value parameters = json::parse(text);
        EXPECT_EQ(pathsOf(ProtocolParameters::numericFields(parameters)),
            (std::vector<std::string>{"centre_pose/x_m", "centre_pose/z_m", "centre_pose/theta_rad",
                "amplitude/x_m", "amplitude/z_m", "amplitude/psi_rad", "linear_speed_m_s",
                "repetitions", "hold_at_ends_s", "estimator_parameters/wls/S",
                "estimator_parameters/wls/et", "estimator_parameters/rls/lambda", "alpha",
                "gains/kd", "gains/kp", "zeta"}))
            << text;
    }
    EXPECT_TRUE(ProtocolParameters::numericFields(json::parse("[1]")).empty());
}

TEST(ProtocolParameters, ReadsANumberAtAPath)
{
    const json::Value parameters =
        json::parse(R"({"amplitude": {"x_m": 0.07, "name": "x"}, "repetitions": 6})");
    EXPECT_EQ(ProtocolParameters::valueAt(parameters, {QStringLiteral("repetitions")}), 6.0);
    EXPECT_EQ(ProtocolParameters::valueAt(
                  parameters, {QStringLiteral("amplitude"), QStringLiteral("x_m")}),
        0.07);
    EXPECT_EQ(ProtocolParameters::valueAt(
                  parameters, {QStringLiteral("amplitude"), QStringLiteral("name")}),
        std::nullopt);
    EXPECT_EQ(ProtocolParameters::valueAt(parameters, {QStringLiteral("amplitude")}), std::nullopt);
    EXPECT_EQ(ProtocolParameters::valueAt(
                  parameters, {QStringLiteral("repetitions"), QStringLiteral("x")}),
        std::nullopt);
    EXPECT_EQ(ProtocolParameters::valueAt(parameters, {QStringLiteral("missing")}), std::nullopt);
}

TEST(ProtocolParameters, SetsANumberAtAPathMakingTheObjectsOnTheWay)
{
    json::Value parameters =
        json::parse(R"({"amplitude": {"x_m": 0.07}, "repetitions": 6, "hold_s": 1})");
    ProtocolParameters::setValueAt(
        parameters, {QStringLiteral("amplitude"), QStringLiteral("x_m")}, json::Value(0.08));
    ProtocolParameters::setValueAt(parameters, {QStringLiteral("repetitions")}, json::Value(4));
    ProtocolParameters::setValueAt(
        parameters, {QStringLiteral("centre_pose"), QStringLiteral("z_m")}, json::Value(0.75));
    ProtocolParameters::setValueAt(
        parameters, {QStringLiteral("hold_s"), QStringLiteral("x")}, json::Value(2));
    ProtocolParameters::setValueAt(parameters, {}, json::Value(1));
    EXPECT_EQ(json::canonicalText(parameters),
        R"({"amplitude":{"x_m":0.08},"centre_pose":{"z_m":0.75},"hold_s":{"x":2},"repetitions":4})");
}

} // namespace
} // namespace genu::ui
