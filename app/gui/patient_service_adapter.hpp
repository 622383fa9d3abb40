#pragma once

#include "app/gui/signed_in_actor.hpp"
#include "database/patient_repository.hpp"
#include "ui/services/patient_service.hpp"

namespace genu::gui {

// PatientService over the clinic database's patient repository, as the signed-in user.
class PatientServiceAdapter : public ui::PatientService {
public:
    PatientServiceAdapter(database::PatientRepository& patients, const SignedInActor& actor)
        : patients_(patients), actor_(actor)
    {
    }

    std::vector<clinical::PatientRecord> search(const clinical::PatientQuery& query) override;
    clinical::PatientRecord patient(std::int64_t id) override;
    std::int64_t add(const clinical::PatientRecord& patient) override;
    void update(const clinical::PatientRecord& patient) override;
    void archive(std::int64_t id) override;
    bool mayEdit() const override;

private:
    database::PatientRepository& patients_;
    const SignedInActor& actor_;
};

} // namespace genu::gui
