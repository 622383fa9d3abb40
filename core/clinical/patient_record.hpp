#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace genu::clinical {

// A patient record (clinical.md "Patients"). Lengths in metres, mass in kg.
struct PatientRecord {
    std::int64_t id = 0; // set by the repository
    std::string mrn;     // medical record number, unique
    std::string givenName;
    std::string familyName;
    std::string birthDate;                   // YYYY-MM-DD
    std::string sex;                         // f, m or x
    std::string affectedSide;                // left or right
    std::string diagnosis;                   // free text
    std::string diagnosisCategory = "other"; // acl-deficient, post-reconstruction, other
    std::optional<double> bodyMassKg;
    std::optional<double> heightM;
    std::optional<double> tibiaLengthM;
    std::optional<double> footLengthM;
    std::string notes;
    bool consent = false;
    bool archived = false;
    std::string createdAt;
    std::string updatedAt;
};

struct PatientQuery {
    std::string text; // matches record number, given or family name (case-insensitive)
    bool includeArchived = false;
};

} // namespace genu::clinical
