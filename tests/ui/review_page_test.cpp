// The review page on a recorded session in a temporary clinic database, through the adapter the
// application uses: the session's samples and events are shown, zoom narrows the plot's x range,
// a window export writes the window's rows, re-analysis replays the whole recording, notes stick.
#include "app/gui/session_history_adapter.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "tests/ui/recorded_session.hpp"
#include "ui/charts/time_series_plot.hpp"
#include "ui/review/review_page.hpp"

#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace genu::ui {
namespace {

class ReviewPageTest : public ::testing::Test {
protected:
    ReviewPageTest()
        : history_(clinic_.db(), clinic_.actor()),
          sessionId_(test::recordSession(
              clinic_.db(), clinic_.therapist(), clinic_.databasePath(), "MRN-R1", kSamples))
    {
        page_.resize(1400, 900);
        page_.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&page_));
        page_.showSession(sessionId_);
    }

    static constexpr std::size_t kSamples = 2000;
    test::ClinicFixture clinic_;
    gui::DatabaseSessionHistory history_;
    std::int64_t sessionId_;
    ReviewPage page_{history_};
};

TEST_F(ReviewPageTest, ShowsTheSessionsSamplesEventsAndSummary)
{
    ASSERT_EQ(page_.shownSession(), sessionId_);
    EXPECT_EQ(page_.samples().size(), kSamples);
    ASSERT_EQ(page_.sessionEvents().size(), 2u);
    EXPECT_EQ(page_.eventTable().rowCount(), 2);
    EXPECT_EQ(page_.sessionTable().rowCount(), 1);
    EXPECT_EQ(page_.sessionTable().item(0, 0)->text(), QString::number(sessionId_));
    // Four tracking-error series, drawn from the recording (decimated to the plot's columns).
    EXPECT_EQ(page_.plot().seriesCount(), 4);
    const QList<QPointF> drawn = page_.plot().drawnPoints(0);
    ASSERT_FALSE(drawn.isEmpty());
    EXPECT_LE(drawn.size(), 2 * page_.plot().columns() + 2);
    EXPECT_NEAR(drawn.back().x(), page_.samples().back().t, 1e-9);
    bool repetitions = false;
    for (int r = 0; r < page_.summaryTable().rowCount(); ++r) {
        if (page_.summaryTable().item(r, 0)->text() == QStringLiteral("Completed repetitions")) {
            repetitions = page_.summaryTable().item(r, 1)->text() == QStringLiteral("3");
        }
    }
    EXPECT_TRUE(repetitions);
    EXPECT_EQ(page_.findChild<QTableWidget*>(QStringLiteral("reviewStages"))->rowCount(), 2);
}

TEST_F(ReviewPageTest, FiltersTheListByPatientAndStatus)
{
    page_.refresh();
    auto* filter = page_.findChild<QLineEdit*>(QStringLiteral("reviewPatientFilter"));
    ASSERT_NE(filter, nullptr);
    QTest::keyClicks(filter, "nobody");
    EXPECT_EQ(page_.sessionTable().rowCount(), 0);
    filter->clear();
    EXPECT_EQ(page_.sessionTable().rowCount(), 1);
    auto* status = page_.findChild<QComboBox*>(QStringLiteral("reviewStatusFilter"));
    status->setCurrentIndex(status->findData(QStringLiteral("aborted")));
    EXPECT_EQ(page_.sessionTable().rowCount(), 0);
    status->setCurrentIndex(status->findData(QStringLiteral("completed")));
    EXPECT_EQ(page_.sessionTable().rowCount(), 1);
}

TEST_F(ReviewPageTest, ZoomNarrowsTheShownRangeAndHomeShowsAll)
{
    auto* tabs = page_.findChild<QTabWidget*>();
    tabs->setCurrentIndex(1);
    QTest::qWait(50);
    const auto [min0, max0] = page_.plot().xRange();
    EXPECT_NEAR(min0, 0.0, 1e-9);
    EXPECT_NEAR(max0, page_.samples().back().t, 1e-9);

    // Shift+drag over the middle third of the chart view.
    auto* view = page_.plot().findChild<QChartView*>();
    ASSERT_NE(view, nullptr);
    QWidget* viewport = view->viewport();
    const int y = viewport->height() / 2;
    QTest::mousePress(
        viewport, Qt::LeftButton, Qt::ShiftModifier, QPoint(viewport->width() / 3, y));
    QTest::mouseRelease(
        viewport, Qt::LeftButton, Qt::ShiftModifier, QPoint(2 * viewport->width() / 3, y));
    const auto [min1, max1] = page_.plot().xRange();
    EXPECT_GT(min1, min0);
    EXPECT_LT(max1, max0);
    EXPECT_LT(max1 - min1, 0.5 * (max0 - min0));

    // The keyboard zooms in further, Home shows everything again.
    page_.plot().setFocus();
    QTest::keyClick(viewport, Qt::Key_Plus);
    const auto [min2, max2] = page_.plot().xRange();
    EXPECT_LT(max2 - min2, max1 - min1);
    page_.findChild<QPushButton*>(QStringLiteral("reviewResetZoom"))->click();
    const auto [min3, max3] = page_.plot().xRange();
    EXPECT_NEAR(min3, min0, 1e-9);
    EXPECT_NEAR(max3, max0, 1e-9);
}

TEST_F(ReviewPageTest, WindowExportWritesTheWindowsRows)
{
    page_.setExportWindow({5.0, 7.0});
    const std::string csv = clinic_.directory().file("window.csv");
    const std::size_t rows = page_.exportWindowTo(ExportFormat::Csv, QString::fromStdString(csv));
    // 5.00 s .. 7.00 s at 100 Hz, both ends included.
    EXPECT_EQ(rows, 201u);
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("tick,t,", 0), 0u) << header;
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
    }
    ASSERT_EQ(lines.size(), 201u);
    EXPECT_EQ(lines.front().rfind("500,5,", 0), 0u) << lines.front();
    EXPECT_EQ(lines.back().rfind("700,7,", 0), 0u) << lines.back();
    EXPECT_FALSE(std::filesystem::exists(csv + ".partial"));

    const std::string json = clinic_.directory().file("window.json");
    EXPECT_EQ(page_.exportWindowTo(ExportFormat::Json, QString::fromStdString(json)), 201u);
    EXPECT_TRUE(std::filesystem::exists(json));
}

TEST_F(ReviewPageTest, AFailedExportLeavesNoFile)
{
    const std::string path = clinic_.directory().file("missing-directory/window.csv");
    EXPECT_THROW(
        page_.exportWindowTo(ExportFormat::Csv, QString::fromStdString(path)), ServiceError);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
    EXPECT_TRUE(page_.findChild<QLabel*>(QStringLiteral("reviewMessage"))->isVisible());
}

TEST_F(ReviewPageTest, ReanalysisWithRlsOfAWlsSessionGivesOneEstimatePerSampleAndIsPlotted)
{
    control::ReplayEstimatorSettings settings;
    settings.kind = control::EstimatorKind::RecursiveLeastSquares;
    settings.recursiveLeastSquares.initialCovariance = Eigen::MatrixXd::Identity(1, 1);
    page_.reanalyse(settings);
    ASSERT_TRUE(page_.reanalysis().has_value());
    const control::EstimateSeries& r = *page_.reanalysis();
    EXPECT_EQ(r.t.size(), kSamples);
    EXPECT_EQ(r.theta.size(), kSamples);
    // The replay finds the plant's Phi_1, 1.5 kg m above what the session recorded.
    EXPECT_NEAR(
        r.theta.back()[0] - page_.samples().front().thetaHat[0], test::kExtraFirstMoment, 1e-2);
    EXPECT_EQ(page_.comparisonPlot().seriesCount(), 2);
    EXPECT_FALSE(page_.comparisonPlot().drawnPoints(1).isEmpty());
    EXPECT_FALSE(
        page_.findChild<QLabel*>(QStringLiteral("reviewReanalysisResult"))->text().isEmpty());
}

TEST_F(ReviewPageTest, ANoteAddedAfterwardsIsStoredAndListed)
{
    auto* time = page_.findChild<QDoubleSpinBox*>(QStringLiteral("reviewNoteTime"));
    time->setValue(3.5);
    QTest::keyClicks(page_.findChild<QLineEdit*>(QStringLiteral("reviewNoteText")),
        "patient reported discomfort");
    page_.findChild<QPushButton*>(QStringLiteral("reviewAddNote"))->click();
    EXPECT_EQ(page_.eventTable().rowCount(), 3);
    const std::vector<clinical::SessionEvent> stored = history_.events(sessionId_);
    const auto note = std::find_if(stored.begin(), stored.end(),
        [](const auto& e) { return e.kind == clinical::EventKind::Annotation; });
    ASSERT_NE(note, stored.end());
    EXPECT_EQ(note->text, "patient reported discomfort");
    EXPECT_DOUBLE_EQ(note->t, 3.5);
    EXPECT_EQ(note->user, test::ClinicFixture::kTherapistName);
}

TEST_F(ReviewPageTest, LegMassUsesTheScaleRecordedWithTheSession)
{
    const clinical::LegMassScale scale = history_.legMassScale(sessionId_);
    EXPECT_DOUBLE_EQ(scale.offset, 0.5);
    EXPECT_DOUBLE_EQ(scale.perKg, 0.25);
    EXPECT_TRUE(history_.legMassScaleNote(sessionId_).empty());
    page_.showSignal(ReviewPage::Signal::LegMass);
    const QList<QPointF> drawn = page_.plot().drawnPoints(0);
    ASSERT_FALSE(drawn.isEmpty());
    EXPECT_NEAR(drawn.front().y(), scale.kilograms(page_.samples().front().thetaHat[0]), 1e-9);
}

} // namespace
} // namespace genu::ui
