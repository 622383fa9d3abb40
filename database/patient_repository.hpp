#pragma once

#include "core/clinical/patient_record.hpp"
#include "database/access_control.hpp"
#include "database/audit_log.hpp"
#include "database/connection.hpp"

#include <optional>
#include <string>
#include <vector>

namespace genu::database {

using clinical::PatientQuery;
using clinical::PatientRecord;

// Throws a Validation error naming the field (mrn, given, family, birth, sex, side, diagnosis,
// diagnosis_category, body_mass_kg, height_m, tibia_length_m, foot_length_m, notes).
void validatePatient(const PatientRecord& patient, const std::string& today);

// Patients: therapists add, change, search and archive (never delete); researchers see
// pseudonymised records only (record number "P<id>", no names, birth year only). Every call is
// audited.
class PatientRepository {
public:
    PatientRepository(Connection& connection, AuditLog& audit)
        : connection_(connection), audit_(audit)
    {
    }

    std::int64_t add(const Actor& actor, const PatientRecord& patient);
    void update(const Actor& actor, const PatientRecord& patient); // by patient.id
    PatientRecord get(const Actor& actor, const std::string& mrn);
    PatientRecord getById(const Actor& actor, std::int64_t id);
    std::vector<PatientRecord> search(const Actor& actor, const PatientQuery& query);
    void archive(const Actor& actor, const std::string& mrn);

    // The pseudonym researchers see for patient ID.
    static std::string pseudonym(std::int64_t id);

private:
    void checkMrnFree(const std::string& mrn, std::int64_t exceptId);

    Connection& connection_;
    AuditLog& audit_;
};

} // namespace genu::database
