#pragma once

// The session report (clinical.md "After the session", issue 7 item 6): an A4 PDF with the clinic's
// header, the patient (identified, or the pseudonym for researchers), the session and its protocol
// version, the therapist, the summary tables, plots drawn from the samples with QPainter (vector
// graphics, not screenshots), the events, the therapist's notes and a signature line, every page
// numbered "n of N". The GUI's review page and `genu-cli session export --format pdf` both render
// it; they gather the data from the session repository.

#include "core/clinical/leg_mass_scale.hpp"
#include "core/clinical/session_record.hpp"
#include "core/telemetry/sample.hpp"

#include <QCoreApplication>
#include <QString>

#include <vector>

namespace genu::ui {

// The QSettings key of the clinic's name on the report header (Genu's settings identity).
inline constexpr const char* kClinicNameSetting = "clinic/name";

struct SessionReportData {
    QString clinicName; // empty: defaultClinicName()
    clinical::SessionRecord session;
    QString patient;            // "Family, Given (MRN)", or the pseudonym
    bool pseudonymised = false; // researchers see no identity
    std::vector<clinical::SessionEvent> events;
    std::vector<telemetry::Sample> samples; // those of the window
    clinical::TimeWindow window;            // what part of the session the report covers
    clinical::LegMassScale legMassScale;
    QString legMassNote; // how the scale was found when not recorded; else empty
    QString generatedBy; // the user who exported it
};

class SessionReport {
    Q_DECLARE_TR_FUNCTIONS(SessionReport)
public:
    static QString defaultClinicName();
    // Renders the report to PATH whole or not at all (a temporary file renamed on success); returns
    // the page count. Throws std::runtime_error naming PATH when it cannot be written.
    static int write(const SessionReportData& data, const QString& path);
};

} // namespace genu::ui
