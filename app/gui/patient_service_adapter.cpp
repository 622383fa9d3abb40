#include "app/gui/patient_service_adapter.hpp"

#include "app/gui/service_call.hpp"

namespace genu::gui {

std::vector<clinical::PatientRecord> PatientServiceAdapter::search(
    const clinical::PatientQuery& query)
{
    return serviceCall(
        "searching patients", [&] { return patients_.search(actor_.actor(), query); });
}

clinical::PatientRecord PatientServiceAdapter::patient(std::int64_t id)
{
    return serviceCall("reading a patient", [&] { return patients_.getById(actor_.actor(), id); });
}

std::int64_t PatientServiceAdapter::add(const clinical::PatientRecord& patient)
{
    return serviceCall("adding a patient", [&] { return patients_.add(actor_.actor(), patient); });
}

void PatientServiceAdapter::update(const clinical::PatientRecord& patient)
{
    serviceCall("changing a patient", [&] { patients_.update(actor_.actor(), patient); });
}

void PatientServiceAdapter::archive(std::int64_t id)
{
    serviceCall("archiving a patient", [&] {
        const database::Actor& actor = actor_.actor();
        patients_.archive(actor, patients_.getById(actor, id).mrn);
    });
}

bool PatientServiceAdapter::mayEdit() const
{
    return actor_.signedIn() &&
        database::allows(actor_.actor().role, database::Permission::EditClinical);
}

} // namespace genu::gui
