#pragma once

// Patient records as the GUI sees them (clinical.md "Patients"). The app implements it over the
// patient repository as the signed-in user: role checks, validation and the audit trail are the
// repository's. A refused record throws ServiceError naming the field (mrn, given, family, birth,
// sex, side, diagnosis, diagnosis_category, body_mass_kg, height_m, tibia_length_m,
// foot_length_m, notes), so that the form shows the message next to it.

#include "core/clinical/patient_record.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace genu::ui {

class PatientService {
public:
    virtual ~PatientService() = default;

    // By record number; researchers get pseudonymised records (record number "P<id>", no names).
    virtual std::vector<clinical::PatientRecord> search(const clinical::PatientQuery& query) = 0;
    virtual clinical::PatientRecord patient(std::int64_t id) = 0;
    // Returns the new record's id.
    virtual std::int64_t add(const clinical::PatientRecord& patient) = 0;
    // By patient.id; every field is replaced.
    virtual void update(const clinical::PatientRecord& patient) = 0;
    // Archive instead of delete: the record and its sessions stay, searches skip it by default.
    virtual void archive(std::int64_t id) = 0;
    // Whether the signed-in user may add, change and archive records (pages disable the buttons).
    virtual bool mayEdit() const = 0;
};

} // namespace genu::ui
