#include "database/clinic_database.hpp"
#include "database/embedded_resources.hpp"
#include "tests/database/support/database_fixture.hpp"

#include <gtest/gtest.h>

#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <set>

namespace genu::database {
namespace {

class ProtocolRepositoryTest : public test::DatabaseTest { };

QJsonObject parameters(const ProtocolVersion& v)
{
    return QJsonDocument::fromJson(QByteArray::fromStdString(v.parameters)).object();
}

TEST_P(ProtocolRepositoryTest, ShippedTemplatesAreThereAfterInit)
{
    auto db = initialise();
    const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
    const auto list = db->protocols().list(therapist);
    ASSERT_EQ(list.size(), protocolResources().size());
    std::set<std::string> exercises;
    for (const ProtocolVersion& v : list) {
        EXPECT_EQ(v.origin, ProtocolOrigin::Template);
        EXPECT_EQ(v.version, 1);
        exercises.insert(v.exercise);
        const QJsonObject p = parameters(v);
        EXPECT_TRUE(p.contains(QStringLiteral("centre_pose"))) << v.name;
        EXPECT_TRUE(p.contains(QStringLiteral("repetitions"))) << v.name;
        EXPECT_LE(p.value(QStringLiteral("linear_speed_m_s")).toVariant().toReal(), 0.02) << v.name;
        EXPECT_TRUE(p.value(QStringLiteral("estimator_parameters"))
                        .toObject()
                        .contains(QStringLiteral("wls")))
            << v.name;
    }
    const std::set<std::string> expected{"flexion-extension", "flexion-extension-rotations",
        "tibial-rotation", "ankle-rotation", "lachman", "pivot-shift"};
    EXPECT_EQ(exercises, expected);
    const ProtocolVersion flexion =
        db->protocols().latest(therapist, "Flexion-extension with hip flexion");
    EXPECT_DOUBLE_EQ(
        parameters(flexion).value(QStringLiteral("angular_speed_rad_s")).toVariant().toReal(),
        2.0 * M_PI / 180.0);
}

TEST_P(ProtocolRepositoryTest, InstallingTemplatesAgainAddsNothing)
{
    auto db = initialise();
    EXPECT_EQ(db->protocols().installTemplates(), 0);
}

TEST_P(ProtocolRepositoryTest, ClinicProtocolsAreVersionedAndOldVersionsKept)
{
    auto db = initialise();
    const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
    ProtocolVersion p = db->protocols().latest(therapist, "Tibial rotation");
    p.name = "Tibial rotation, gentle";
    p.parameters = R"({"amplitude": {"psi_rad": 0.05}, "repetitions": 5})";
    const ProtocolVersion v1 = db->protocols().save(therapist, p);
    EXPECT_EQ(v1.version, 1);
    EXPECT_EQ(v1.origin, ProtocolOrigin::Clinic);
    p.parameters = R"({"amplitude": {"psi_rad": 0.08}, "repetitions": 5})";
    p.mode = "active";
    const ProtocolVersion v2 = db->protocols().save(therapist, p);
    EXPECT_EQ(v2.version, 2);
    EXPECT_NE(v1.id, v2.id);
    const auto versions = db->protocols().versions(therapist, "Tibial rotation, gentle");
    ASSERT_EQ(versions.size(), 2u);
    EXPECT_EQ(versions[0].mode, "passive");
    EXPECT_EQ(versions[1].mode, "active");
    EXPECT_EQ(db->protocols().byId(therapist, v1.id).parameters,
        R"({"amplitude":{"psi_rad":0.05},"repetitions":5})");
}

TEST_P(ProtocolRepositoryTest, TemplatesCannotBeOverwrittenAndBadProtocolsAreRefused)
{
    auto db = initialise();
    const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
    ProtocolVersion p = db->protocols().latest(therapist, "Lachman test");
    const auto fieldOf = [&](const ProtocolVersion& v) {
        try {
            db->protocols().save(therapist, v);
            return std::string();
        } catch (const DatabaseError& e) {
            return e.field();
        }
    };
    EXPECT_EQ(fieldOf(p), "name");
    p.name = "My Lachman";
    ProtocolVersion bad = p;
    bad.exercise = "juggling";
    EXPECT_EQ(fieldOf(bad), "exercise");
    bad = p;
    bad.mode = "fast";
    EXPECT_EQ(fieldOf(bad), "mode");
    bad = p;
    bad.estimator = "kalman";
    EXPECT_EQ(fieldOf(bad), "estimator");
    bad = p;
    bad.parameters = "{not json";
    EXPECT_EQ(fieldOf(bad), "parameters");
    bad = p;
    bad.name = "name \xC3";
    EXPECT_EQ(fieldOf(bad), "name");
    EXPECT_EQ(fieldOf(p), "");
}

GENU_DATABASE_TEST_SUITE(ProtocolRepositoryTest);

} // namespace
} // namespace genu::database
