// The protocols page on a temporary clinic through the real adapters: the shipped templates in the
// library, the editor's validation against the CF1 robot and a patient (with the reason when it is
// rejected), saving clinic versions, the speed confirmation and the path preview.
#include "app/gui/patient_service_adapter.hpp"
#include "app/gui/protocol_service_adapter.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/robot_description_loader.hpp"
#include "tests/ui/clinic_fixture.hpp"
#include "ui/charts/time_series_plot.hpp"
#include "ui/protocols/protocol_editor.hpp"
#include "ui/protocols/protocol_preview.hpp"
#include "ui/protocols/protocol_table_model.hpp"
#include "ui/protocols/protocols_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QTest>
#include <QTreeWidget>

#include <gtest/gtest.h>

#include <memory>

namespace genu::ui {
namespace {

const QString kFlexionExtension = QStringLiteral("Flexion-extension with hip flexion");

class ProtocolsPageTest : public ::testing::Test {
protected:
    ProtocolsPageTest()
        : patients_(clinic_.db().patients(), clinic_.actor()),
          protocols_(
              clinic_.db().protocols(), clinic_.db().patients(), clinic_.db().sessions(),
              [] { return model::parseRobotDescription(model::builtinRobotDescriptionJson()); },
              clinic_.actor()),
          page_(std::make_unique<ProtocolsPage>(protocols_, patients_))
    {
        page_->resize(1400, 900);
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

    // Opens the editor on the newest version of NAME.
    ProtocolEditor* edit(const QString& name)
    {
        page_->selectProtocol(name);
        EXPECT_TRUE(page_->shown().has_value());
        EXPECT_EQ(page_->shown()->name, name.toStdString());
        page_->findChild<QPushButton*>(QStringLiteral("editButton"))->click();
        EXPECT_TRUE(page_->editor()->isVisible());
        return page_->editor();
    }

    void setBox(const char* path, double value)
    {
        QDoubleSpinBox* box = page_->editor()->parameterBox(QString::fromLatin1(path));
        ASSERT_NE(box, nullptr) << path;
        box->selectAll();
        QTest::keyClicks(box, QString::number(value));
        QTest::keyClick(box, Qt::Key_Enter);
        ASSERT_DOUBLE_EQ(box->value(), value) << path;
    }

    void rename(const QString& name)
    {
        auto* edit = child<QLineEdit>("nameEdit");
        edit->selectAll();
        QTest::keyClicks(edit, name);
    }

    test::ClinicFixture clinic_;
    gui::PatientServiceAdapter patients_;
    gui::ProtocolServiceAdapter protocols_;
    std::unique_ptr<ProtocolsPage> page_;
};

TEST_F(ProtocolsPageTest, TheLibraryListsTheShippedTemplatesWithTheirParameters)
{
    ASSERT_EQ(page_->model()->rowCount(), 10);
    const int row = page_->model()->rowOfName(kFlexionExtension.toStdString());
    ASSERT_GE(row, 0);
    EXPECT_EQ(page_->model()->index(row, ProtocolTableModel::Origin).data().toString(),
        QStringLiteral("Template"));
    EXPECT_EQ(page_->model()->index(row, ProtocolTableModel::Version).data().toInt(), 1);

    page_->selectProtocol(kFlexionExtension);
    const QList<QTreeWidgetItem*> amplitude = page_->parameterTree()->findItems(
        QStringLiteral("Amplitude x (half the travel)"), Qt::MatchExactly | Qt::MatchRecursive);
    ASSERT_EQ(amplitude.size(), 1);
    EXPECT_EQ(amplitude[0]->text(1), QStringLiteral("70.0 mm"));
    EXPECT_TRUE(child<QPushButton>("editButton")->text().contains(QStringLiteral("Copy")));
}

TEST_F(ProtocolsPageTest, ATooLargeAmplitudeIsRejectedWithTheReasonAndNotSaved)
{
    ProtocolEditor* editor = edit(kFlexionExtension);
    setBox("amplitude/x_m", 300.0);
    click("validateButton");

    ASSERT_TRUE(editor->lastCheck().has_value());
    EXPECT_FALSE(editor->lastCheck()->ok);
    const QStringList reasons = editor->reasons();
    ASSERT_FALSE(reasons.isEmpty());
    EXPECT_FALSE(reasons.front().isEmpty());
    EXPECT_TRUE(child<QLabel>("validationStatus")->text().contains(QStringLiteral("Rejected")));

    const std::size_t before = protocols_.list().size();
    click("saveButton");
    EXPECT_TRUE(editor->message().contains(QStringLiteral("Not saved")));
    EXPECT_EQ(protocols_.list().size(), before);
    EXPECT_TRUE(editor->isVisible());
}

TEST_F(ProtocolsPageTest, AValidEditSavesAClinicCopyAndThenItsNextVersion)
{
    ProtocolEditor* editor = edit(kFlexionExtension);
    rename(QStringLiteral("Flexion-extension, short"));
    setBox("repetitions", 4.0);
    setBox("amplitude/x_m", 80.0);
    click("saveButton");

    ASSERT_TRUE(editor->lastCheck().has_value());
    EXPECT_TRUE(editor->lastCheck()->ok)
        << (editor->reasons().isEmpty() ? std::string() : editor->reasons().front().toStdString());
    std::vector<clinical::ProtocolVersion> versions =
        protocols_.versions("Flexion-extension, short");
    ASSERT_EQ(versions.size(), 1u);
    EXPECT_EQ(versions[0].origin, clinical::ProtocolOrigin::Clinic);
    EXPECT_EQ(versions[0].version, 1);
    EXPECT_TRUE(versions[0].parameters.find("\"repetitions\":4") != std::string::npos)
        << versions[0].parameters;
    EXPECT_TRUE(versions[0].parameters.find("\"x_m\":0.08") != std::string::npos)
        << versions[0].parameters;
    // Untouched numbers keep their exact stored value.
    EXPECT_TRUE(versions[0].parameters.find("0.03490658503988659") != std::string::npos)
        << versions[0].parameters;
    EXPECT_FALSE(page_->editor()->isVisible()); // back in the library, on the saved protocol
    ASSERT_TRUE(page_->shown().has_value());
    EXPECT_EQ(page_->shown()->name, "Flexion-extension, short");
    EXPECT_TRUE(page_->message().contains(QStringLiteral("version 1")));

    // The template itself is unchanged.
    EXPECT_EQ(protocols_.versions(kFlexionExtension.toStdString()).size(), 1u);

    edit(QStringLiteral("Flexion-extension, short"));
    setBox("hold_at_ends_s", 2.0);
    click("saveButton");
    versions = protocols_.versions("Flexion-extension, short");
    ASSERT_EQ(versions.size(), 2u);
    EXPECT_EQ(versions[1].version, 2);
    EXPECT_EQ(page_->shown()->version, 2);
}

TEST_F(ProtocolsPageTest, SavingUnderTheTemplatesNameIsRefusedOnTheNameField)
{
    ProtocolEditor* editor = edit(kFlexionExtension);
    rename(kFlexionExtension);
    click("saveButton");
    EXPECT_TRUE(editor->nameError().contains(QStringLiteral("template")))
        << editor->nameError().toStdString();
    EXPECT_EQ(protocols_.versions(kFlexionExtension.toStdString()).size(), 1u);
}

TEST_F(ProtocolsPageTest, AFasterSpeedNeedsTheConfirmation)
{
    ProtocolEditor* editor = edit(kFlexionExtension);
    auto* confirm = child<QCheckBox>("highSpeedCheck");
    EXPECT_FALSE(confirm->isEnabled());
    setBox("linear_speed_m_s", 30.0);
    EXPECT_TRUE(confirm->isEnabled());
    click("validateButton");
    ASSERT_TRUE(editor->lastCheck().has_value());
    EXPECT_FALSE(editor->lastCheck()->ok);
    ASSERT_FALSE(editor->reasons().isEmpty());
    EXPECT_TRUE(editor->reasons().front().contains(QStringLiteral("high_speed_confirmed")))
        << editor->reasons().front().toStdString();

    QTest::mouseClick(confirm, Qt::LeftButton, {},
        QPoint(confirm->fontMetrics().height() / 2, confirm->height() / 2));
    ASSERT_TRUE(confirm->isChecked());
    EXPECT_FALSE(editor->lastCheck().has_value()); // a change asks for validation again
    click("validateButton");
    ASSERT_TRUE(editor->lastCheck().has_value());
    for (const QString& reason : editor->reasons()) {
        EXPECT_FALSE(reason.contains(QStringLiteral("high_speed_confirmed")))
            << reason.toStdString();
    }
    EXPECT_TRUE(
        editor->protocol().parameters.find("\"high_speed_confirmed\":true") != std::string::npos);
}

TEST_F(ProtocolsPageTest, ValidationUsesThePatientsLegMassAndShowsTheEstimatorChoiceAndThePreview)
{
    clinical::PatientRecord p;
    p.mrn = "MRN-9001";
    p.givenName = "Marta";
    p.familyName = "Gil";
    p.birthDate = "1970-01-01";
    p.sex = "f";
    p.affectedSide = "left";
    p.bodyMassKg = 60.0;
    const std::int64_t id = patients_.add(p);
    p.mrn = "MRN-9002";
    p.bodyMassKg = 160.0;
    const std::int64_t heavy = patients_.add(p);

    ProtocolEditor* editor = edit(kFlexionExtension);
    // Centred at x = 0 with 80 mm the path fits a light leg; its rear end (x = -80 mm) brings q23
    // to its force margin on CF1 with a heavy one.
    setBox("centre_pose/x_m", 0.0);
    setBox("amplitude/x_m", 80.0);
    QComboBox* patient = editor->patientBox();
    patient->setCurrentIndex(patient->findData(QVariant::fromValue<qint64>(id)));
    ASSERT_GT(patient->currentIndex(), 0);
    click("validateButton");

    ASSERT_TRUE(editor->lastCheck().has_value());
    const ProtocolCheck& check = *editor->lastCheck();
    EXPECT_TRUE(check.ok) << (check.reasons.empty() ? std::string() : check.reasons.front());
    EXPECT_NEAR(check.legMassKg, 0.061 * 60.0, 1e-9);
    EXPECT_TRUE(check.legMassSource.find("body mass") != std::string::npos) << check.legMassSource;
    EXPECT_EQ(check.estimator, "wls"); // automatic, passive
    EXPECT_FALSE(check.estimatorReason.empty());
    EXPECT_TRUE(child<QLabel>("estimatorReason")
                    ->text()
                    .contains(QString::fromStdString(check.estimatorReason)));
    EXPECT_GT(check.durationS, 0.0);

    EXPECT_GT(editor->preview()->pointCount(), 100u);
    EXPECT_FALSE(editor->preview()->pathPlot()->drawnPoints(0).isEmpty());
    EXPECT_FALSE(editor->preview()->anglePlot()->drawnPoints(0).isEmpty());
    // The path is the ellipse's lower half: x spans twice the 80 mm amplitude.
    double xMin = 1e9;
    double xMax = -1e9;
    for (const PlannedPoint& point : check.path) {
        xMin = std::min(xMin, point.x);
        xMax = std::max(xMax, point.x);
    }
    EXPECT_NEAR(xMax - xMin, 0.16, 1e-3);

    // A heavier leg: the expected actuator forces leave the drives' range, and the reason says so.
    patient->setCurrentIndex(patient->findData(QVariant::fromValue<qint64>(heavy)));
    click("validateButton");
    ASSERT_TRUE(editor->lastCheck().has_value());
    EXPECT_FALSE(editor->lastCheck()->ok);
    EXPECT_NEAR(editor->lastCheck()->legMassKg, 0.061 * 160.0, 1e-9);
    ASSERT_FALSE(editor->reasons().isEmpty());
    EXPECT_TRUE(editor->reasons().front().contains(QStringLiteral("force")))
        << editor->reasons().front().toStdString();
    patient->setCurrentIndex(patient->findData(QVariant::fromValue<qint64>(id)));

    // Active mode: the automatic choice follows.
    auto* mode = child<QComboBox>("modeCombo");
    mode->setCurrentIndex(mode->findData(QStringLiteral("active")));
    click("validateButton");
    ASSERT_TRUE(editor->lastCheck().has_value());
    EXPECT_EQ(editor->lastCheck()->estimator, "rls");
}

} // namespace
} // namespace genu::ui
