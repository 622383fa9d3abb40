// The PDF session report through the adapter, as the review page and genu-cli export it: a valid
// PDF of at least two pages, the patient identified for therapists and pseudonymised for
// researchers, nothing left behind when the file cannot be written.
#include "app/gui/session_history_adapter.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "tests/ui/recorded_session.hpp"
#include "ui/reports/session_report.hpp"
#include "ui/reports/session_summary.hpp"

#include <QFile>

#include <gtest/gtest.h>

#include <filesystem>

namespace genu::ui {
namespace {

QByteArray contents(const std::string& path)
{
    QFile f(QString::fromStdString(path));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// Page objects of the PDF: "/Type /Page" not followed by "s" (which would be the page tree).
int pageObjects(const QByteArray& pdf)
{
    int n = 0;
    for (qsizetype at = pdf.indexOf("/Type /Page"); at >= 0;
         at = pdf.indexOf("/Type /Page", at + 1)) {
        n += pdf.mid(at + 11, 1) != "s" ? 1 : 0;
    }
    return n;
}

class SessionReportTest : public ::testing::Test {
protected:
    test::ClinicFixture clinic_;
    gui::DatabaseSessionHistory history_{
        clinic_.db(), clinic_.actor(), QStringLiteral("Clínica Genu Valencia")};
    std::int64_t sessionId_ = test::recordSession(
        clinic_.db(), clinic_.therapist(), clinic_.databasePath(), "MRN-P1", 3000);
};

TEST_F(SessionReportTest, ExportWritesAValidPdfOfSeveralPages)
{
    const std::string path = clinic_.directory().file("report.pdf");
    const std::size_t pages = history_.exportSession(sessionId_, ExportFormat::Pdf, {}, path);
    EXPECT_GE(pages, 2u);
    const QByteArray pdf = contents(path);
    ASSERT_TRUE(pdf.startsWith("%PDF-")) << pdf.left(16).toStdString();
    EXPECT_TRUE(pdf.trimmed().endsWith("%%EOF"));
    EXPECT_EQ(static_cast<std::size_t>(pageObjects(pdf)), pages);
    EXPECT_GE(pageObjects(pdf), 2);
    EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST_F(SessionReportTest, ReportDataIdentifiesThePatientForTherapistsOnly)
{
    SessionReportData data = history_.reportData(sessionId_, {});
    EXPECT_FALSE(data.pseudonymised);
    EXPECT_EQ(data.patient, QStringLiteral("Ruiz, Ana (MRN-P1)"));
    EXPECT_EQ(data.samples.size(), 3000u);
    EXPECT_EQ(data.events.size(), 2u);
    EXPECT_TRUE(data.legMassNote.isEmpty());

    clinic_.actor().signIn(clinic_.addUser("researcher", clinical::Role::Researcher));
    data = history_.reportData(sessionId_, {5.0, 6.0});
    EXPECT_TRUE(data.pseudonymised);
    EXPECT_EQ(data.patient.toStdString().find("Ruiz"), std::string::npos);
    EXPECT_EQ(data.patient.toStdString().find("MRN-P1"), std::string::npos);
    EXPECT_EQ(data.samples.size(), 101u);
    EXPECT_TRUE(data.events.empty())
        << "the window holds neither the alarm at 3.75 s nor the stage at 15 s";
    const std::string path = clinic_.directory().file("research.pdf");
    EXPECT_GE(history_.exportSession(sessionId_, ExportFormat::Pdf, {5.0, 6.0}, path), 2u);
    EXPECT_TRUE(contents(path).startsWith("%PDF-"));
}

TEST_F(SessionReportTest, AFailedExportLeavesNoFile)
{
    const std::string path = clinic_.directory().file("no-such-directory/report.pdf");
    EXPECT_THROW(history_.exportSession(sessionId_, ExportFormat::Pdf, {}, path), ServiceError);
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_THROW(history_.exportSession(
                     sessionId_ + 100, ExportFormat::Pdf, {}, clinic_.directory().file("none.pdf")),
        ServiceError);
    EXPECT_FALSE(std::filesystem::exists(clinic_.directory().file("none.pdf")));
}

TEST_F(SessionReportTest, SummaryHasTheMetricsPerStageAndActuator)
{
    const SessionReportData data = history_.reportData(sessionId_, {});
    const SessionSummary s =
        summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_NEAR(s.durationS, 29.99, 1e-9);
    ASSERT_EQ(s.stages.size(), 2u);
    EXPECT_EQ(s.stages[0].samples + s.stages[1].samples, 3000u);
    EXPECT_EQ(s.repetitions, 3);
    EXPECT_EQ(s.alarms, 1);
    EXPECT_EQ(s.highAlarms, 1);
    // e_j = 1 mm sin(t + j): mean |e| over many periods is 2/pi mm.
    EXPECT_NEAR(s.maeMm[0], 2.0 / M_PI, 0.05);
    // Recorded before the leg was weighed: its last estimate, named as such.
    EXPECT_FALSE(s.legMassWeighed);
    ASSERT_TRUE(s.legMassKg.has_value());
    EXPECT_DOUBLE_EQ(*s.legMassKg, data.legMassScale.kilograms(data.samples.back().thetaHat[0]));
    ASSERT_TRUE(s.legMassBandKg.has_value());
    EXPECT_DOUBLE_EQ(*s.legMassBandKg, 1.96 * 0.01 / 0.25);
    EXPECT_TRUE(legMassText(s).endsWith(QStringLiteral("(last estimate)")))
        << legMassText(s).toStdString();
}

TEST_F(SessionReportTest, ALegNotMeasuredSaysSoWithItsReasonAndNoNumber)
{
    SessionReportData data = history_.reportData(sessionId_, {});
    data.session.summary =
        R"json({"leg_mass_kg": null, "leg_mass_band_kg": null, "leg_mass_source": "stage 0 (set-up)",
                              "leg_mass_reason": "the session ended before the leg was weighed"})json";
    const SessionSummary s =
        summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_TRUE(s.legMassWeighed);
    EXPECT_FALSE(s.legMassKg.has_value());
    EXPECT_EQ(legMassText(s),
        QStringLiteral("not measured: the session ended before the leg was weighed"));
    data.session.summary =
        R"json({"leg_mass_kg": 4.27, "leg_mass_band_kg": 0.15, "leg_mass_source": "stage 0 (warm-up)"})json";
    const SessionSummary weighed =
        summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_EQ(legMassText(weighed),
        QStringLiteral("4.27 kg +- 0.15 kg (95 %), weighed in stage 0 (warm-up)"));
    // The report writes what the summary says.
    const std::string path = clinic_.directory().file("not-measured.pdf");
    data.session.summary =
        R"json({"leg_mass_kg": null, "leg_mass_source": "stage 0", "leg_mass_reason": "no motion"})json";
    EXPECT_GT(SessionReport::write(data, QString::fromStdString(path)), 0);
}

TEST_F(SessionReportTest, AnActiveSessionsEffortIsInTheSummaryAndTheReport)
{
    SessionReportData data = history_.reportData(sessionId_, {});
    data.session.summary = R"json({"mode": "active", "effort": {"ticks": 900, "band_n": 5.0,
        "peak_assisting_n": 6.4, "peak_resisting_n": 31.6, "work_j": -8.57, "repetitions": [
        {"index": 0, "peak_assisting_n": 4.2, "peak_resisting_n": 31.6, "work_j": -1.52}]}})json";
    SessionSummary s = summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_EQ(effortText(s),
        QStringLiteral(
            "helping up to 6.4 N, resisting up to 31.6 N, work -8.57 J (band +- 5.0 N)"));
    const std::string path = clinic_.directory().file("effort.pdf");
    EXPECT_GT(SessionReport::write(data, QString::fromStdString(path)), 0);
    data.session.summary = R"json({"mode": "active", "effort": null})json";
    s = summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_EQ(effortText(s), QStringLiteral("not measured"));
    data.session.summary = R"json({"mode": "passive"})json";
    s = summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_TRUE(effortText(s).isEmpty());   // a passive session has no effort row
    EXPECT_TRUE(guidanceText(s).isEmpty()); // nor a guidance one
}

TEST_F(SessionReportTest, AGuidedSessionsGuidanceIsInTheSummaryAndTheReport)
{
    SessionReportData data = history_.reportData(sessionId_, {});
    data.session.summary = R"json({"mode": "active", "guidance": {"initial_percent": 50,
        "final_percent": 20, "corridor_half_width_mm": 10}})json";
    const SessionSummary s =
        summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_EQ(
        guidanceText(s), QStringLiteral("50 % at the start, 20 % at the end (corridor +- 10 mm)"));
    const std::string path = clinic_.directory().file("guided.pdf");
    EXPECT_GT(SessionReport::write(data, QString::fromStdString(path)), 0);
}

TEST_F(SessionReportTest, AnIsokineticSessionsLoadRangeIsInTheSummaryAndTheReport)
{
    SessionReportData data = history_.reportData(sessionId_, {});
    data.session.summary = R"json({"mode": "active", "isokinetic": {"set_speed_mm_s": 20,
        "load_range_ticks": 3875, "load_range_s": 38.75, "mean_speed_mm_s": 20.37,
        "peak_n": 42.6, "repetitions": [{"index": 0, "load_range_ticks": 848,
        "mean_speed_mm_s": 20.36, "peak_n": 42.6, "peak_path_time_s": 62.7, "work_j": 6.93}]}})json";
    SessionSummary s = summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_EQ(isokineticText(s),
        QStringLiteral("set 20 mm/s: held at 20.4 mm/s for 38.8 s, peak 42.6 N"));
    const std::string path = clinic_.directory().file("isokinetic.pdf");
    EXPECT_GT(SessionReport::write(data, QString::fromStdString(path)), 0);
    data.session.summary = R"json({"mode": "active", "isokinetic": null})json";
    s = summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_EQ(isokineticText(s),
        QStringLiteral("not measured: the patient never pressed for the set speed"));
    data.session.summary = R"json({"mode": "active", "effort": null})json";
    s = summariseSession(data.session, data.events, data.samples, data.legMassScale);
    EXPECT_TRUE(isokineticText(s).isEmpty()); // not isokinetic: no row
}

} // namespace
} // namespace genu::ui
