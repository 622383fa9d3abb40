#include "hardware/paper_experiment.hpp"

#include <gtest/gtest.h>

namespace {

using genu::hardware::ExperimentController;
using genu::hardware::ExperimentResult;

// The paper's scenario shortened to 56 s (8 s of motion per stage, 4 s holds): same stages and payloads.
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
    EXPECT_GT(r.stages[1].maeMm[1], 2.0 * r.stages[0].maeMm[1]); // tracking degrades with the payload
    EXPECT_EQ(r.deadlineMisses, 0u);
    EXPECT_GT(r.simulatedSeconds, 56.0);
}

TEST(PaperExperiment, LeastSquaresEstimatorsFollowThePayloadStepThatPdgDoesNot)
{
    const ExperimentResult pdg = shortRun(ExperimentController::PdG);
    for (ExperimentController c : {ExperimentController::WindowLeastSquares, ExperimentController::RecursiveLeastSquares}) {
        const ExperimentResult r = shortRun(c);
        // Stage 2 is the payload step (+25 kg); what happens when it comes off is not asserted here.
        ASSERT_GE(r.stages.size(), 2u) << r.controller;
        EXPECT_LT(r.stages[1].phi1Mae, 0.75 * pdg.stages[1].phi1Mae) << r.controller;
        EXPECT_LT(r.stages[1].maeMm[1], pdg.stages[1].maeMm[1]) << r.controller;
        EXPECT_LT(r.stages[0].phi1Mae, 1.0) << r.controller;
    }
}

} // namespace
