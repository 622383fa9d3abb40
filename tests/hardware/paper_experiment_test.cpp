#include "hardware/paper_experiment.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using genu::hardware::ExperimentController;
using genu::hardware::ExperimentResult;

// The paper's scenario shortened to 56 s (8 s of motion per stage, 4 s holds): same stages and
// payloads.
ExperimentResult shortRun(ExperimentController controller)
{
    auto o = genu::hardware::defaultExperimentOptions();
    o.controller = controller;
    o.scenario.exerciseDuration = 8.0;
    o.scenario.holdDuration = 4.0;
    o.scenario.envelopeRamp = 2.0;
    return genu::hardware::runPaperExperiment(o);
}

TEST(PaperExperiment, ShortRunHasFiveStagesWithTheScheduledPayloads)
{
    const ExperimentResult r = shortRun(ExperimentController::PdG);
    ASSERT_TRUE(r.completed) << r.fault;
    ASSERT_EQ(r.stages.size(), 5u);
    const double payloads[] = {0.0, 25.0, 0.0, 15.0, 0.0};
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(r.stages[i].index, static_cast<int>(i) + 1);
        EXPECT_EQ(r.stages[i].payloadKg, payloads[i]);
        EXPECT_NEAR(r.stages[i].phi1True, r.stages[0].phi1True + payloads[i], 1e-12);
    }
    // PD+G keeps its estimate: the error of Phi_1 is the payload.
    EXPECT_NEAR(r.stages[1].phi1Mae, 25.0, 0.1);
    EXPECT_EQ(r.rvPhi1, 0.0);
    EXPECT_GT(
        r.stages[1].maeMm[1], 2.0 * r.stages[0].maeMm[1]); // tracking degrades with the payload
    EXPECT_EQ(r.deadlineMisses, 0u);
    EXPECT_GT(r.simulatedSeconds, 56.0);
}

TEST(PaperExperiment, LeastSquaresEstimatorsFollowThePayloadStepThatPdgDoesNot)
{
    const ExperimentResult pdg = shortRun(ExperimentController::PdG);
    for (ExperimentController c :
        {ExperimentController::WindowLeastSquares, ExperimentController::RecursiveLeastSquares}) {
        const ExperimentResult r = shortRun(c);
        // Stage 2 is the payload step (+25 kg); what happens when it comes off is not asserted
        // here.
        ASSERT_GE(r.stages.size(), 2u) << r.controller;
        EXPECT_LT(r.stages[1].phi1Mae, 0.75 * pdg.stages[1].phi1Mae) << r.controller;
        EXPECT_LT(r.stages[1].maeMm[1], pdg.stages[1].maeMm[1]) << r.controller;
        EXPECT_LT(r.stages[0].phi1Mae, 1.0) << r.controller;
    }
}

} // namespace

// The whole 580 s scenario with each controller, once: every run reaches the end of the path, and
// the twin shows the paper's findings (section 4.2, Tables 5 and 6).
TEST(PaperExperiment, FullScenarioShowsThePapersFindingsForAllFourControllers)
{
    std::vector<ExperimentResult> runs;
    for (ExperimentController c :
        {ExperimentController::PdG, ExperimentController::WindowLeastSquares,
            ExperimentController::RecursiveLeastSquares, ExperimentController::Adaptive}) {
        auto o = genu::hardware::defaultExperimentOptions();
        o.controller = c;
        runs.push_back(genu::hardware::runPaperExperiment(o));
        const ExperimentResult& r = runs.back();
        ASSERT_TRUE(r.completed) << r.controller << ": " << r.fault;
        ASSERT_EQ(r.stages.size(), 5u) << r.controller;
        EXPECT_GT(r.simulatedSeconds, 580.0) << r.controller;
        EXPECT_EQ(r.deadlineMisses, 0u) << r.controller;
    }
    const ExperimentResult& pdg = runs[0];
    const ExperimentResult& wls = runs[1];
    const ExperimentResult& rls = runs[2];
    const ExperimentResult& adaptive = runs[3];
    constexpr std::size_t q23 = 1;

    // PD+G's tracking degrades with the payload (stages 2 and 4 against the payload-free 1, 3, 5).
    for (std::size_t loaded : {1u, 3u}) {
        for (std::size_t free : {0u, 2u, 4u}) {
            EXPECT_GT(pdg.stages[loaded].maeMm[q23], 2.0 * pdg.stages[free].maeMm[q23])
                << loaded << " " << free;
        }
    }
    // WLS, RLS and the adaptive controller hold it: clearly below PD+G's in stages 2 and 4.
    for (const ExperimentResult* r : {&wls, &rls, &adaptive}) {
        for (std::size_t loaded : {1u, 3u}) {
            EXPECT_LT(r->stages[loaded].maeMm[q23], 0.6 * pdg.stages[loaded].maeMm[q23])
                << r->controller << " " << loaded;
        }
        EXPECT_LT(r->maeMm[q23], pdg.maeMm[q23]) << r->controller;
    }
    // RLS estimates Phi_1 better than WLS; WLS's estimate varies least, the adaptive one most.
    EXPECT_LT(rls.phi1Mae, wls.phi1Mae);
    EXPECT_LT(wls.rvPhi1, rls.rvPhi1);
    EXPECT_LT(rls.rvPhi1, adaptive.rvPhi1);
    // WLS performs few estimations (a few hundred solves in 58,000 ticks).
    EXPECT_LT(wls.estimatorSolves, 1000u);
    // The adaptive controller's action varies most.
    for (const ExperimentResult* r : {&pdg, &wls, &rls}) {
        EXPECT_GT(adaptive.rvControlN[q23], r->rvControlN[q23]) << r->controller;
    }
    // PD+G never changes its estimate.
    EXPECT_EQ(pdg.rvPhi1, 0.0);
}
