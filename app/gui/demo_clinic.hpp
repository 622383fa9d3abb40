#pragma once

// A demonstration clinic in a temporary directory, for `genu --screenshot DIR` and for trying the
// application without touching a real clinic: an administrator, two therapists and a researcher,
// a few patients with realistic records and sessions run on the digital twin in fast mode.

#include "database/clinic_database.hpp"

#include <QSettings>
#include <QTemporaryDir>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace genu::gui {

// What the demo clinic holds besides its accounts and patients.
enum class DemoContent {
    RecordsOnly,  // no sessions: quick (tests)
    WithSessions, // sessions run on the twin in fast mode (a few seconds each)
};

class DemoClinic {
public:
    static constexpr const char* kAdministratorName = "admin";
    static constexpr const char* kTherapistName = "laura.martinez";
    static constexpr const char* kPassword = "demo-clinic-2026";

    // Throws std::runtime_error when the temporary directory cannot be made, DatabaseError when
    // the database cannot be seeded.
    explicit DemoClinic(DemoContent content = DemoContent::WithSessions);

    database::ClinicDatabase& db() noexcept { return *db_; }
    const database::Actor& administrator() const noexcept { return administrator_; }
    const database::Actor& therapist() const noexcept { return therapist_; }
    // Settings of the demo (a temporary file), so that a screenshot run never changes the user's.
    QSettings& settings() noexcept { return *settings_; }
    std::string directory() const { return directory_.path().toStdString(); }
    // The newest recorded session (the review page's screenshot shows it); none without sessions.
    std::optional<std::int64_t> newestSession() const noexcept { return newestSession_; }

private:
    void addUsers();
    void addPatients();
    // Sessions on the digital twin in fast mode through the session runner (the live view's and
    // genu-cli's), recorded like clinical ones: passive and active exercises and a Lachman test.
    void addSessions();

    QTemporaryDir directory_;
    std::unique_ptr<database::ClinicDatabase> db_;
    std::unique_ptr<QSettings> settings_;
    database::Actor administrator_;
    database::Actor therapist_;
    std::optional<std::int64_t> newestSession_;
};

} // namespace genu::gui
