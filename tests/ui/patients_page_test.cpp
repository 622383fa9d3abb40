// The patients page on a temporary clinic through the real patient adapter: the record form
// (typed in with Qt Test), its validation messages next to the refused field, search and filters,
// archive, and one patient's history with its trend.
#include "app/gui/patient_service_adapter.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "tests/support/session_events.hpp"
#include "ui/charts/time_series_plot.hpp"
#include "ui/patients/patient_form.hpp"
#include "ui/patients/patient_history_view.hpp"
#include "ui/patients/patient_table_model.hpp"
#include "ui/patients/patients_page.hpp"
#include "ui/patients/session_trends.hpp"
#include "ui/services/service_error.hpp"
#include "ui/services/session_history_service.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>

#include <gtest/gtest.h>

#include <memory>

namespace genu::ui {
namespace {

// The history the page reads, straight from the session repository (the review helper's adapter
// serves the application; this page needs only the sessions of a patient).
class RepositorySessionHistory : public SessionHistoryService {
public:
    RepositorySessionHistory(database::SessionRepository& sessions, const gui::SignedInActor& actor)
        : sessions_(sessions), actor_(actor)
    {
    }
    std::vector<clinical::SessionRecord> sessionsOfPatient(const std::string& mrn) override
    {
        return sessions_.list(actor_.actor(), mrn);
    }
    std::vector<clinical::SessionRecord> allSessions() override
    {
        return sessions_.list(actor_.actor(), std::nullopt);
    }
    clinical::SessionRecord session(std::int64_t id) override
    {
        return sessions_.get(actor_.actor(), id);
    }
    std::vector<clinical::SessionEvent> events(std::int64_t id) override
    {
        return sessions_.events(actor_.actor(), id);
    }
    std::vector<telemetry::Sample> samples(
        std::int64_t id, const clinical::TimeWindow& window) override
    {
        return sessions_.samples(actor_.actor(), id, window);
    }
    clinical::LegMassScale legMassScale(std::int64_t) override { return {}; }
    void annotate(std::int64_t id, double t, const std::string& text) override
    {
        sessions_.addEvent(actor_.actor(), id, test::annotation(t, text));
    }
    std::size_t exportSession(
        std::int64_t, ExportFormat, const clinical::TimeWindow&, const std::string&) override
    {
        throw ServiceError("export is the review page's");
    }

private:
    database::SessionRepository& sessions_;
    const gui::SignedInActor& actor_;
};

clinical::PatientRecord patient(const std::string& mrn, const std::string& family,
    const std::string& side, const std::string& category)
{
    clinical::PatientRecord p;
    p.mrn = mrn;
    p.givenName = "Ana";
    p.familyName = family;
    p.birthDate = "1980-04-12";
    p.sex = "f";
    p.affectedSide = side;
    p.diagnosisCategory = category;
    p.bodyMassKg = 68.0;
    p.consent = true;
    return p;
}

class PatientsPageTest : public ::testing::Test {
protected:
    PatientsPageTest()
        : patients_(clinic_.db().patients(), clinic_.actor()),
          history_(clinic_.db().sessions(), clinic_.actor()),
          page_(std::make_unique<PatientsPage>(patients_, history_))
    {
        page_->resize(1200, 800);
        page_->show();
    }

    template <typename T> T* child(const char* name) const
    {
        T* w = page_->findChild<T*>(QString::fromLatin1(name));
        EXPECT_NE(w, nullptr) << name;
        return w;
    }

    void click(const char* button)
    {
        QTest::mouseClick(child<QPushButton>(button), Qt::LeftButton);
    }

    // Types a complete, valid record into the form (opened with New).
    void typeRecord(const QString& mrn, const QString& massKg)
    {
        click("newButton");
        QTest::keyClicks(child<QLineEdit>("mrnEdit"), mrn);
        QTest::keyClicks(child<QLineEdit>("givenEdit"), QStringLiteral("Lucia"));
        QTest::keyClicks(child<QLineEdit>("familyEdit"), QStringLiteral("Martinez"));
        child<QDateEdit>("birthEdit")->setDate(QDate(1975, 3, 2));
        auto* sex = child<QComboBox>("sexCombo");
        sex->setCurrentIndex(sex->findData(QStringLiteral("f")));
        auto* side = child<QComboBox>("sideCombo");
        side->setCurrentIndex(side->findData(QStringLiteral("right")));
        QTest::keyClicks(child<QLineEdit>("diagnosisEdit"), QStringLiteral("ACL rupture"));
        auto* category = child<QComboBox>("categoryCombo");
        category->setCurrentIndex(category->findData(QStringLiteral("acl-deficient")));
        auto* mass = child<QDoubleSpinBox>("bodyMassSpin");
        mass->selectAll();
        QTest::keyClicks(mass, massKg);
        auto* tibia = child<QDoubleSpinBox>("tibiaSpin");
        tibia->selectAll();
        QTest::keyClicks(tibia, QStringLiteral("41"));
        auto* consent = child<QCheckBox>("consentCheck");
        QTest::mouseClick(consent, Qt::LeftButton, {},
            QPoint(consent->fontMetrics().height() / 2, consent->height() / 2));
    }

    std::size_t stored() { return patients_.search({"", true}).size(); }

    test::ClinicFixture clinic_;
    gui::PatientServiceAdapter patients_;
    RepositorySessionHistory history_;
    std::unique_ptr<PatientsPage> page_;
};

TEST_F(PatientsPageTest, CreatesThePatientTypedIntoTheFormAndListsIt)
{
    typeRecord(QStringLiteral("MRN-1001"), QStringLiteral("72"));
    click("saveButton");

    const std::vector<clinical::PatientRecord> all = patients_.search({});
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].mrn, "MRN-1001");
    EXPECT_EQ(all[0].familyName, "Martinez");
    EXPECT_EQ(all[0].birthDate, "1975-03-02");
    EXPECT_EQ(all[0].affectedSide, "right");
    EXPECT_EQ(all[0].diagnosisCategory, "acl-deficient");
    ASSERT_TRUE(all[0].bodyMassKg.has_value());
    EXPECT_DOUBLE_EQ(*all[0].bodyMassKg, 72.0);
    ASSERT_TRUE(all[0].tibiaLengthM.has_value());
    EXPECT_NEAR(*all[0].tibiaLengthM, 0.41, 1e-12);
    EXPECT_FALSE(all[0].heightM.has_value()); // left at "not recorded"
    EXPECT_TRUE(all[0].consent);

    ASSERT_EQ(page_->model()->rowCount(), 1);
    EXPECT_EQ(page_->model()->index(0, PatientTableModel::RecordNumber).data().toString(),
        QStringLiteral("MRN-1001"));
    EXPECT_EQ(page_->selectedPatientId(), all[0].id); // the new record is selected in the list
    EXPECT_TRUE(page_->table()->isVisible());
}

TEST_F(PatientsPageTest, AMassOutsideTheRangeIsShownOnTheMassFieldAndNothingIsSaved)
{
    typeRecord(QStringLiteral("MRN-1002"), QStringLiteral("300"));
    click("saveButton");

    const QString error = page_->form()->fieldError("body_mass_kg");
    EXPECT_TRUE(error.contains(QStringLiteral("300"))) << error.toStdString();
    EXPECT_TRUE(error.contains(QStringLiteral("250"))) << error.toStdString();
    EXPECT_TRUE(page_->form()->fieldError("mrn").isEmpty());
    EXPECT_TRUE(page_->form()->isVisible()); // the form stays open with what was typed
    EXPECT_EQ(stored(), 0u);

    // Corrected, it saves and the message goes.
    auto* mass = child<QDoubleSpinBox>("bodyMassSpin");
    mass->selectAll();
    QTest::keyClicks(mass, QStringLiteral("80"));
    click("saveButton");
    EXPECT_TRUE(page_->form()->fieldError("body_mass_kg").isEmpty());
    EXPECT_EQ(stored(), 1u);
}

TEST_F(PatientsPageTest, AFutureBirthDateAndAMissingSideAreNamedOnTheirFields)
{
    typeRecord(QStringLiteral("MRN-1003"), QStringLiteral("70"));
    child<QDateEdit>("birthEdit")->setDate(QDate::currentDate().addYears(1));
    click("saveButton");
    EXPECT_TRUE(page_->form()->fieldError("birth").contains(QStringLiteral("future")))
        << page_->form()->fieldError("birth").toStdString();

    child<QDateEdit>("birthEdit")->setDate(QDate(1990, 1, 1));
    child<QComboBox>("sideCombo")->setCurrentIndex(0); // "(choose)"
    click("saveButton");
    EXPECT_TRUE(page_->form()->fieldError("birth").isEmpty());
    EXPECT_FALSE(page_->form()->fieldError("side").isEmpty());
    EXPECT_EQ(stored(), 0u);
}

TEST_F(PatientsPageTest, ADuplicateRecordNumberIsRefusedOnTheRecordNumberField)
{
    patients_.add(patient("MRN-2000", "García", "left", "other"));
    page_->refresh();
    typeRecord(QStringLiteral("MRN-2000"), QStringLiteral("70"));
    click("saveButton");

    EXPECT_TRUE(page_->form()->fieldError("mrn").contains(QStringLiteral("already exists")))
        << page_->form()->fieldError("mrn").toStdString();
    EXPECT_EQ(stored(), 1u);
}

TEST_F(PatientsPageTest, SearchAndFiltersNarrowTheList)
{
    patients_.add(patient("MRN-3001", "García", "left", "acl-deficient"));
    patients_.add(patient("MRN-3002", "López", "right", "post-reconstruction"));
    patients_.add(patient("MRN-3003", "Garrido", "right", "acl-deficient"));
    page_->refresh();
    ASSERT_EQ(page_->model()->rowCount(), 3);

    QTest::keyClicks(child<QLineEdit>("searchEdit"), QStringLiteral("gar"));
    QTest::keyClick(child<QLineEdit>("searchEdit"), Qt::Key_Return);
    EXPECT_EQ(page_->model()->rowCount(), 2);

    auto* side = child<QComboBox>("sideFilter");
    side->setCurrentIndex(side->findData(QStringLiteral("right")));
    ASSERT_EQ(page_->model()->rowCount(), 1);
    EXPECT_EQ(page_->model()->patientAt(0)->mrn, "MRN-3003");

    child<QLineEdit>("searchEdit")->clear();
    page_->refresh();
    EXPECT_EQ(page_->model()->rowCount(), 2); // both right knees
    auto* category = child<QComboBox>("categoryFilter");
    category->setCurrentIndex(category->findData(QStringLiteral("post-reconstruction")));
    ASSERT_EQ(page_->model()->rowCount(), 1);
    EXPECT_EQ(page_->model()->patientAt(0)->mrn, "MRN-3002");

    // The search text also finds record numbers.
    side->setCurrentIndex(0);
    category->setCurrentIndex(0);
    QTest::keyClicks(child<QLineEdit>("searchEdit"), QStringLiteral("3001"));
    page_->refresh();
    ASSERT_EQ(page_->model()->rowCount(), 1);
    EXPECT_EQ(page_->model()->patientAt(0)->familyName, "García");
}

TEST_F(PatientsPageTest, ArchiveHidesThePatientUnlessArchivedAreShown)
{
    const std::int64_t id = patients_.add(patient("MRN-4001", "Ruiz", "left", "other"));
    patients_.add(patient("MRN-4002", "Sanz", "left", "other"));
    page_->refresh();
    page_->selectPatient(id);
    click("archiveButton");
    EXPECT_EQ(stored(), 2u); // asked first
    EXPECT_EQ(page_->model()->rowCount(), 2);
    click("confirmArchiveButton");

    ASSERT_EQ(page_->model()->rowCount(), 1);
    EXPECT_EQ(page_->model()->patientAt(0)->mrn, "MRN-4002");
    EXPECT_TRUE(patients_.patient(id).archived); // kept, not deleted

    QTest::mouseClick(child<QCheckBox>("archivedFilter"), Qt::LeftButton);
    ASSERT_EQ(page_->model()->rowCount(), 2);
    const int row = page_->model()->rowOf(id);
    ASSERT_GE(row, 0);
    EXPECT_EQ(page_->model()->index(row, PatientTableModel::Status).data().toString(),
        QStringLiteral("Archived"));
    page_->selectPatient(id);
    EXPECT_FALSE(child<QPushButton>("archiveButton")->isEnabled());
    EXPECT_FALSE(child<QPushButton>("startSessionButton")->isEnabled());
}

TEST_F(PatientsPageTest, StartSessionAsksForTheSelectedPatient)
{
    const std::int64_t id = patients_.add(patient("MRN-5001", "Vidal", "right", "other"));
    page_->refresh();
    page_->selectPatient(id);
    QSignalSpy spy(page_.get(), &PatientsPage::startSessionRequested);
    click("startSessionButton");
    ASSERT_EQ(spy.count(), 1);
    EXPECT_EQ(spy.at(0).at(0).value<qint64>(), id);
}

TEST_F(PatientsPageTest, HistoryListsTheSessionsWithTheirTrendAndOpensOneForReview)
{
    const std::int64_t id = patients_.add(patient("MRN-6001", "Navarro", "left", "acl-deficient"));
    const clinical::ProtocolVersion protocol =
        clinic_.db().protocols().list(clinic_.therapist()).front();
    clinical::SessionStart start;
    start.patientId = id;
    start.protocolVersionId = protocol.id;
    start.side = "left";
    start.robotDescription = std::string(model::builtinRobotDescriptionJson());
    start.softwareVersion = "test";
    start.estimator = "wls";
    start.estimatorParameters = "{}";
    start.gains = "{}";
    database::SessionRepository& sessions = clinic_.db().sessions();
    const std::int64_t first = sessions.create(clinic_.therapist(), start);
    sessions.finish(clinic_.therapist(), first, clinical::SessionStatus::Completed,
        R"({"leg_mass_kg": 4.1, "overall": {"mae_mm": [1.5, 2.5, 0.5, 1.0]},
                        "range_of_motion": {"x_m": 0.2, "z_m": 0.04, "theta_rad": 0.1, "psi_rad": 0.0}})");
    const std::int64_t second = sessions.create(clinic_.therapist(), start);
    sessions.finish(clinic_.therapist(), second, clinical::SessionStatus::Completed,
        R"({"leg_mass_kg": 4.3, "overall": {"mae_mm": [1.0, 2.0, 0.5, 1.0]}, "lachman": {"displacement_m": 0.006}})");
    page_->refresh();
    page_->selectPatient(id);
    click("historyButton");

    PatientHistoryView* view = page_->historyView();
    ASSERT_TRUE(view->isVisible());
    ASSERT_EQ(view->sessionsTable()->model()->rowCount(), 2);
    ASSERT_EQ(view->trend().size(), 2u); // oldest first
    EXPECT_EQ(view->trend()[0].sessionId, first);
    EXPECT_DOUBLE_EQ(view->trend()[0].legMassKg.value_or(0.0), 4.1);
    EXPECT_DOUBLE_EQ(view->trend()[0].trackingErrorMm.value_or(0.0), 2.5);
    EXPECT_NEAR(view->trend()[0].rangeXMm.value_or(0.0), 200.0, 1e-9);
    EXPECT_FALSE(view->trend()[0].lachmanMm.has_value());
    EXPECT_NEAR(view->trend()[1].lachmanMm.value_or(0.0), 6.0, 1e-9);
    EXPECT_EQ(view->legMassPlot()->drawnPoints(0).size(), 2);
    EXPECT_FALSE(view->effortPlot()->isVisibleTo(view)); // no active exercise yet

    // An active exercise's effort joins the trend: its own plot, shown once there is one.
    const std::int64_t third = sessions.create(clinic_.therapist(), start);
    sessions.finish(clinic_.therapist(), third, clinical::SessionStatus::Completed,
        R"({"leg_mass_kg": 4.2, "effort": {"peak_resisting_n": 31.5, "peak_assisting_n": 6.0}})");
    page_->refresh();
    page_->selectPatient(id);
    click("historyButton");
    view = page_->historyView();
    ASSERT_EQ(view->trend().size(), 3u);
    EXPECT_DOUBLE_EQ(view->trend()[2].effortResistingN.value_or(0.0), 31.5);
    EXPECT_DOUBLE_EQ(view->trend()[2].effortAssistingN.value_or(0.0), 6.0);
    EXPECT_FALSE(view->trend()[0].effortResistingN.has_value());
    EXPECT_TRUE(view->effortPlot()->isVisibleTo(view));
    EXPECT_EQ(view->effortPlot()->drawnPoints(0).size(), 1);
    EXPECT_FALSE(view->isokineticPlot()->isVisibleTo(view)); // no isokinetic test yet

    // An isokinetic test's strength joins it: its peak at the set speed, beside the speed.
    const std::int64_t fourth = sessions.create(clinic_.therapist(), start);
    sessions.finish(clinic_.therapist(), fourth, clinical::SessionStatus::Completed,
        R"({"leg_mass_kg": 4.2, "effort": {"peak_resisting_n": 0, "peak_assisting_n": 44.0},
            "isokinetic": {"set_speed_mm_s": 20, "peak_n": 42.6}})");
    page_->refresh();
    page_->selectPatient(id);
    click("historyButton");
    view = page_->historyView();
    ASSERT_EQ(view->trend().size(), 4u);
    EXPECT_DOUBLE_EQ(view->trend()[3].isokineticPeakN.value_or(0.0), 42.6);
    EXPECT_DOUBLE_EQ(view->trend()[3].isokineticSpeedMmS.value_or(0.0), 20.0);
    EXPECT_FALSE(view->trend()[2].isokineticPeakN.has_value());
    EXPECT_TRUE(view->isokineticPlot()->isVisibleTo(view));
    EXPECT_EQ(view->isokineticPlot()->drawnPoints(0).size(), 1);
    EXPECT_EQ(view->isokineticPlot()->drawnPoints(1).size(), 1);

    QSignalSpy spy(page_.get(), &PatientsPage::reviewSessionRequested);
    QTableView* table = view->sessionsTable();
    const QRect cell = table->visualRect(table->model()->index(0, 0)); // newest first
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, {}, cell.center());
    ASSERT_GE(spy.count(), 1);
    EXPECT_EQ(spy.at(0).at(0).value<qint64>(), fourth);
}

TEST(SessionTrends, RangeOfMotionIsThePeakToPeakOfTheMeasuredPose)
{
    std::vector<telemetry::Sample> samples(3);
    samples[0].pose = {0.01, 0.70, 0.00, -0.05};
    samples[1].pose = {-0.09, 0.74, 0.10, 0.02};
    samples[2].pose = {0.11, 0.71, -0.02, 0.00};
    SessionTrendPoint point;
    EXPECT_TRUE(needsSamples(point));
    measure(point, std::span<const telemetry::Sample>(samples.data(), 0));
    EXPECT_FALSE(hasRange(point));
    measure(point, samples);
    ASSERT_TRUE(hasRange(point));
    EXPECT_FALSE(needsSamples(point));
    EXPECT_FALSE(point.lachmanMm.has_value()); // not a Lachman test
    EXPECT_NEAR(point.rangeXMm.value_or(0.0), 200.0, 1e-9);
    EXPECT_NEAR(point.rangeZMm.value_or(0.0), 40.0, 1e-9);
    EXPECT_NEAR(point.rangeThetaDeg.value_or(0.0), 0.12 * 180.0 / 3.14159265358979323846, 1e-9);
    EXPECT_NEAR(point.rangePsiDeg.value_or(0.0), 0.07 * 180.0 / 3.14159265358979323846, 1e-9);
}

TEST(SessionTrends, ALachmanDisplacementIsMeasuredInTheTestStage)
{
    std::vector<telemetry::Sample> samples(5);
    samples[0].pose = {0.00, 0.70, 0.0, 0.0}; // set-up: moves 30 mm, not part of the test
    samples[1].pose = {0.03, 0.70, 0.0, 0.0};
    samples[1].stage = 1;
    samples[2].pose = {0.033, 0.704, 0.0, 0.0};
    samples[2].stage = 1;
    samples[3].pose = {0.0318, 0.7024, 0.0, 0.0};
    samples[3].stage = 1;
    samples[4].pose = {0.00, 0.70, 0.0, 0.0};
    samples[4].stage = 2;
    SessionTrendPoint point;
    point.lachman = true;
    point.rangeXMm = 1.0; // the summary had the range: only the displacement is missing
    ASSERT_TRUE(needsSamples(point));
    measure(point, samples);
    EXPECT_NEAR(point.lachmanMm.value_or(0.0), 5.0, 1e-9);
    EXPECT_DOUBLE_EQ(point.rangeXMm.value_or(0.0), 1.0);
}

TEST(SessionTrends, SummaryValuesAreReadInDisplayUnitsAndMissingOnesStayEmpty)
{
    clinical::SessionRecord s;
    s.id = 7;
    s.startedAt = "2026-03-01T10:00:00.000Z";
    s.legMassKg = 4.5;
    s.summary =
        R"({"exercise": "lachman", "overall": {"mae_mm": [0.5, 3.25, 1.0, 2.0]}, "lachman": {"displacement_m": 0.0072}})";
    const SessionTrendPoint p = trendPointOf(s);
    EXPECT_TRUE(p.startedAt.isValid());
    EXPECT_DOUBLE_EQ(p.legMassKg.value_or(0.0), 4.5);
    EXPECT_DOUBLE_EQ(p.trackingErrorMm.value_or(0.0), 3.25);
    EXPECT_NEAR(p.lachmanMm.value_or(0.0), 7.2, 1e-12);
    EXPECT_TRUE(p.lachman);
    EXPECT_FALSE(hasRange(p));

    s.summary.clear();
    s.legMassKg.reset();
    const SessionTrendPoint empty = trendPointOf(s);
    EXPECT_FALSE(empty.legMassKg || empty.trackingErrorMm || empty.lachmanMm);
}

TEST_F(PatientsPageTest, AResearcherSeesPseudonymsAndCannotEdit)
{
    patients_.add(patient("MRN-7001", "Ortega", "left", "other"));
    clinic_.actor().signIn(clinic_.addUser("researcher", clinical::Role::Researcher));
    page_->refresh();
    ASSERT_EQ(page_->model()->rowCount(), 1);
    EXPECT_NE(page_->model()->patientAt(0)->mrn, "MRN-7001");
    EXPECT_TRUE(page_->model()->patientAt(0)->familyName.empty());
    EXPECT_FALSE(child<QPushButton>("newButton")->isEnabled());
    page_->selectPatient(page_->model()->patientAt(0)->id);
    EXPECT_FALSE(child<QPushButton>("editButton")->isEnabled());
    EXPECT_TRUE(child<QPushButton>("historyButton")->isEnabled());
}

} // namespace
} // namespace genu::ui
