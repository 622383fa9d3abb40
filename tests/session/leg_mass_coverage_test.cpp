// The leg mass against the twin's truth (issue 12, docs/leg-mass.md): on every shipped protocol,
// with WLS and RLS, legs of 3-12 kg whose centres of mass lie up to 15 cm from the platform centre
// (a fixed seed set), on the calibrated twin and on twins whose masses and friction are 20-30 % off
// the controller's belief (the belief then identified on that twin with `genu-cli identify`, as a
// lab commissions its robot). A measured leg mass is within 5 % or 0.2 kg (the larger) of the
// truth, its band is never 0 and covers the truth in at least 90 % of the sessions; a session that
// could not measure it says so (null, with a reason); on the calibrated twin every protocol
// measures it with one estimator at least, on the mismatched ones at least half of the sessions
// do. Headless rehearsals (nothing recorded) on the fast clock, in-process.

#include "app/session/session_runner.hpp"
#include "core/clinical/leg_mass_model.hpp"
#include "core/json/json_value.hpp"
#include "core/model/robot_description_loader.hpp"
#include "database/clinic_database.hpp"
#include "hardware/paper_experiment.hpp"
#include "tests/session/mismatched_twin.hpp"
#include "tests/session/test_clinic.hpp"
#include "tests/support/process_runner.hpp"
#include "tests/support/shipped_protocols.hpp"
#include "tests/support/text_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace genu;

constexpr std::uint64_t kSeeds[] = {11, 12, 13};
// What a measured leg mass must meet: within the larger of relative and absoluteKg of the truth,
// bands that cover the truth in at least coverage of the measured sessions, and at least
// measuredShare of the sessions measured (the rest say why not).
struct Target {
    double relative = 0.0;
    double absoluteKg = 0.0;
    double coverage = 0.0;
    double measuredShare = 0.0;
    bool everyProtocol = false; // every protocol measured by one estimator at least
};
// Issue 12's target. On the calibrated twin every protocol measures the leg.
constexpr Target kCalibrated{0.05, 0.2, 0.9, 0.9, true};
// On twins 20-30 % off the belief the measured sessions meet the same target, but the bands of
// many are too wide to count as a measurement (docs/leg-mass.md: 21 of 40 measured, the tibial
// rotation in none): they say "not measured" instead. This holds that standing.
constexpr Target kMismatched{0.05, 0.2, 0.9, 0.5, false};
constexpr double kComReachM = 0.15;

struct Leg {
    double massKg = 0.0;
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();
};

// The shipped templates, each path the leg is weighed on once: a guided template weighs it exactly
// as its tracked twin (the same path; the guidance engages after the weighing), which covers it.
std::vector<test::ShippedProtocol> weighingPaths()
{
    std::vector<test::ShippedProtocol> paths;
    for (test::ShippedProtocol& p : test::shippedProtocols()) {
        if (p.parameters.find("guidance_percent") == nullptr) {
            paths.push_back(std::move(p));
        }
    }
    return paths;
}

// A leg of 3-12 kg, its centre of mass forward of and above the platform centre (where a boot puts
// it), at most kComReachM away; each protocol's from its own stream of the seed, so that a new
// template changes no other protocol's legs.
Leg drawLeg(std::uint64_t seed, const std::string& protocol)
{
    std::uint64_t hash = 14695981039346656037ull; // FNV-1a
    for (const char c : protocol) {
        hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    }
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
        static_cast<std::uint32_t>(hash), static_cast<std::uint32_t>(hash >> 32)};
    std::mt19937_64 random(sequence);
    std::uniform_real_distribution<double> mass(3.0, 12.0), x(0.0, 0.15), y(-0.06, 0.06),
        z(0.0, 0.12);
    Leg leg;
    leg.massKg = mass(random);
    leg.centreOfMass = Eigen::Vector3d(x(random), y(random), z(random));
    if (leg.centreOfMass.norm() > kComReachM) {
        leg.centreOfMass *= kComReachM / leg.centreOfMass.norm();
    }
    return leg;
}

struct Outcome {
    std::string protocol, estimator;
    Leg leg;
    std::optional<double> massKg, bandKg;
    std::string reason;
    std::string finalState;
    std::string rejected; // the validation refused the protocol for this leg on this robot
};

class LegMassCoverage : public ::testing::Test {
protected:
    model::RobotDescription identifiedOn(const model::RobotDescription& twin)
    {
        return test::identifiedOn(twin, clinic_.file("twin.json"), clinic_.file("identified.json"));
    }

    Outcome run(const std::string& protocol, const std::string& estimator, const Leg& leg,
        const std::optional<model::RobotDescription>& believed,
        const std::optional<model::RobotDescription>& twin)
    {
        session::SessionRequest request;
        // A patient whose expected leg (the estimate's prior) is a tenth lighter than the twin's.
        request.patientMrn = clinic_.patientForLeg(leg.massKg, 1.1);
        request.protocolName = protocol;
        request.estimator = estimator;
        request.clock = session::ClockMode::Fast;
        request.rehearsal = true;
        request.legMassKg = leg.massKg;
        request.legCentreOfMass = leg.centreOfMass;
        request.believedRobot = believed;
        request.twinRobot = twin;
        Outcome o;
        o.protocol = protocol;
        o.estimator = estimator;
        o.leg = leg;
        session::SessionRunner runner(clinic_.db(), clinic_.therapist(), clinic_.settings());
        try {
            runner.prepare(request);
        } catch (const session::SessionError& e) {
            // A heavy leg on a heavier robot may need more force than the drives have: refused
            // before anything moves, as it should be, and not a leg-mass result.
            o.rejected = e.what();
            return o;
        }
        runner.start();
        runner.run();
        const session::SessionOutcome outcome = runner.finish();
        const json::Value summary = json::parse(outcome.summary);
        if (const json::Value* m = summary.find("leg_mass_kg"); m != nullptr && m->isNumber()) {
            o.massKg = m->asNumber();
        }
        if (const json::Value* b = summary.find("leg_mass_band_kg");
            b != nullptr && b->isNumber()) {
            o.bandKg = b->asNumber();
        }
        if (const json::Value* r = summary.find("leg_mass_reason"); r != nullptr && r->isString()) {
            o.reason = r->asString();
        }
        if (const json::Value* s = summary.find("final_state"); s != nullptr && s->isString()) {
            o.finalState = s->asString();
        }
        return o;
    }

    // Every protocol, both estimators, every seed's leg; twinFor(seed) gives the (belief, twin)
    // pair.
    template <class TwinFor> void checkAll(TwinFor twinFor, const Target& target)
    {
        std::vector<Outcome> outcomes;
        for (const std::uint64_t seed : kSeeds) {
            const auto [believed, twin] = twinFor(seed);
            for (const test::ShippedProtocol& p : weighingPaths()) {
                const Leg leg = drawLeg(seed, p.version.name);
                for (const char* estimator : {"wls", "rls"}) {
                    outcomes.push_back(run(p.version.name, estimator, leg, believed, twin));
                }
            }
        }
        int measured = 0, covered = 0, rejected = 0;
        std::map<std::string, int> measuredBy;
        for (const Outcome& o : outcomes) {
            const std::string what =
                o.protocol + ", " + o.estimator + ", leg " + std::to_string(o.leg.massKg) + " kg";
            if (!o.rejected.empty()) {
                ++rejected;
                std::cout << what << ": refused: " << o.rejected << "\n";
                continue;
            }
            if (!o.massKg) {
                std::cout << what << ": not measured: " << o.reason << "\n";
                EXPECT_FALSE(o.reason.empty()) << what << ": not measured and no reason";
                EXPECT_FALSE(o.bandKg) << what;
                continue;
            }
            ++measured;
            ++measuredBy[o.protocol];
            const double error = *o.massKg - o.leg.massKg;
            const double tolerance = std::max(target.relative * o.leg.massKg, target.absoluteKg);
            EXPECT_LE(std::abs(error), tolerance) << what << ": estimate " << *o.massKg;
            ASSERT_TRUE(o.bandKg) << what;
            EXPECT_GT(*o.bandKg, 0.0) << what;
            covered += std::abs(error) <= *o.bandKg ? 1 : 0;
            std::cout << what << ": " << *o.massKg << " +- " << *o.bandKg << " (" << o.finalState
                      << ")\n";
        }
        if (target.everyProtocol) {
            for (const test::ShippedProtocol& p : weighingPaths()) {
                EXPECT_GE(measuredBy[p.version.name], 1)
                    << p.version.name << ": the leg is never measured";
            }
        }
        EXPECT_GE(static_cast<double>(measured) /
                static_cast<double>(outcomes.size() - static_cast<std::size_t>(rejected)),
            target.measuredShare)
            << measured << " of " << outcomes.size() - static_cast<std::size_t>(rejected)
            << " sessions measured the leg";
        EXPECT_LE(rejected, static_cast<int>(outcomes.size()) / 10)
            << "most legs must be able to run";
        ASSERT_GT(measured, 0);
        EXPECT_GE(static_cast<double>(covered) / measured, target.coverage)
            << covered << " of " << measured << " bands cover the twin's leg";
    }

    test::TestClinic clinic_;
};

using Pair =
    std::pair<std::optional<model::RobotDescription>, std::optional<model::RobotDescription>>;

TEST_F(LegMassCoverage, OnTheCalibratedTwin)
{
    checkAll([](std::uint64_t) { return Pair{}; }, kCalibrated);
}

TEST_F(LegMassCoverage, OnTwinsTwentyToThirtyPercentOffTheBelief)
{
    checkAll(
        [this](std::uint64_t seed) {
            const model::RobotDescription twin = test::mismatchedTwin(seed);
            return Pair{identifiedOn(twin), twin};
        },
        kMismatched);
}

} // namespace
