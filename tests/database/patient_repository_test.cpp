#include "database/clinic_database.hpp"
#include "tests/database/support/database_fixture.hpp"

#include <gtest/gtest.h>

namespace genu::database {
namespace {

class PatientRepositoryTest : public test::DatabaseTest {
protected:
    void SetUp() override
    {
        test::DatabaseTest::SetUp();
        if (HasFatalFailure()) {
            return;
        }
        db_ = initialise();
        therapist_ = login(*db_, "therapist", test::kTherapistPassword);
    }

    // The field a refused patient is refused for ("" when it is accepted).
    std::string refusedField(const PatientRecord& p)
    {
        try {
            db_->patients().add(therapist_, p);
            return "";
        } catch (const DatabaseError& e) {
            EXPECT_EQ(e.kind(), ErrorKind::Validation) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind(e.field() + ": ", 0), 0u) << e.what();
            return e.field();
        }
    }

    std::unique_ptr<ClinicDatabase> db_;
    Actor therapist_;
};

TEST_P(PatientRepositoryTest, AddedPatientReadsBackFieldForField)
{
    const PatientRecord p = examplePatient("MRN-0001");
    const std::int64_t id = db_->patients().add(therapist_, p);
    const PatientRecord r = db_->patients().get(therapist_, "MRN-0001");
    EXPECT_EQ(r.id, id);
    EXPECT_EQ(r.givenName, p.givenName);
    EXPECT_EQ(r.familyName, "García");
    EXPECT_EQ(r.birthDate, p.birthDate);
    EXPECT_EQ(r.sex, "f");
    EXPECT_EQ(r.affectedSide, "left");
    EXPECT_EQ(r.diagnosisCategory, "acl-deficient");
    EXPECT_EQ(r.bodyMassKg, p.bodyMassKg);
    EXPECT_EQ(r.heightM, p.heightM);
    EXPECT_EQ(r.tibiaLengthM, p.tibiaLengthM);
    EXPECT_EQ(r.footLengthM, p.footLengthM);
    EXPECT_TRUE(r.consent);
    EXPECT_FALSE(r.archived);
    EXPECT_FALSE(r.createdAt.empty());
}

TEST_P(PatientRepositoryTest, ValidationNamesTheField)
{
    PatientRecord p = examplePatient("MRN-V");
    p.birthDate = "2999-01-01";
    EXPECT_EQ(refusedField(p), "birth");
    p.birthDate = "1980-02-30";
    EXPECT_EQ(refusedField(p), "birth");
    p = examplePatient("MRN-V");
    p.bodyMassKg = 19.9;
    EXPECT_EQ(refusedField(p), "body_mass_kg");
    p.bodyMassKg = 250.1;
    EXPECT_EQ(refusedField(p), "body_mass_kg");
    p.bodyMassKg = std::nan("");
    EXPECT_EQ(refusedField(p), "body_mass_kg");
    p = examplePatient("MRN-V");
    p.sex = "q";
    EXPECT_EQ(refusedField(p), "sex");
    p = examplePatient("MRN-V");
    p.affectedSide = "both";
    EXPECT_EQ(refusedField(p), "side");
    p = examplePatient("");
    EXPECT_EQ(refusedField(p), "mrn");
    p = examplePatient("MRN-V");
    p.diagnosisCategory = "flu";
    EXPECT_EQ(refusedField(p), "diagnosis_category");
    p = examplePatient("MRN-V");
    p.bodyMassKg = 20.0;
    EXPECT_EQ(refusedField(p), "");
    p = examplePatient("MRN-W");
    p.bodyMassKg = 250.0;
    EXPECT_EQ(refusedField(p), "");
}

TEST_P(PatientRepositoryTest, DuplicateRecordNumberIsRefused)
{
    db_->patients().add(therapist_, examplePatient("MRN-DUP"));
    EXPECT_EQ(refusedField(examplePatient("MRN-DUP")), "mrn");
    PatientRecord other = examplePatient("MRN-OTHER");
    other.id = db_->patients().add(therapist_, other);
    other.mrn = "MRN-DUP";
    try {
        db_->patients().update(therapist_, other);
        FAIL() << "renamed onto an existing record number";
    } catch (const DatabaseError& e) {
        EXPECT_EQ(e.field(), "mrn");
    }
}

TEST_P(PatientRepositoryTest, HostileTextIsStoredVerbatimOrRefusedClearly)
{
    const std::string quotes = "O'Brien \"the\" `quoted` \\back\\slash";
    const std::string sql = "Robert'); DROP TABLE patients; --";
    const std::string unicode = "Zoë 中文 ñandú 😀 \xE2\x80\xAE";
    const std::string longText(10240, 'x');
    PatientRecord p = examplePatient(sql);
    p.givenName = quotes;
    p.familyName = unicode;
    p.diagnosis = longText;
    p.notes = "line 1\nline 2\ttab; 100% _under_";
    db_->patients().add(therapist_, p);
    const PatientRecord r = db_->patients().get(therapist_, sql);
    EXPECT_EQ(r.mrn, sql);
    EXPECT_EQ(r.givenName, quotes);
    EXPECT_EQ(r.familyName, unicode);
    EXPECT_EQ(r.diagnosis, longText);
    EXPECT_EQ(r.notes, p.notes);
    EXPECT_EQ(db_->patients().search(therapist_, {}).size(), 1u) << "the table survived";

    PatientRecord tooLong = examplePatient("MRN-LONG");
    tooLong.givenName = std::string(10240, 'n');
    EXPECT_EQ(refusedField(tooLong), "given");
    PatientRecord invalid = examplePatient("MRN-UTF8");
    invalid.familyName = "Mu\xC3\x28ller";
    EXPECT_EQ(refusedField(invalid), "family");
    invalid.familyName = "overlong \xC0\xAF";
    EXPECT_EQ(refusedField(invalid), "family");
    invalid.familyName = "surrogate \xED\xA0\x80";
    EXPECT_EQ(refusedField(invalid), "family");
    invalid.familyName = std::string("nul \0 inside", 12);
    EXPECT_EQ(refusedField(invalid), "family");
    PatientRecord badMrn = examplePatient("\xFF\xFE");
    EXPECT_EQ(refusedField(badMrn), "mrn");
}

TEST_P(PatientRepositoryTest, SearchMatchesNamesAndRecordNumbersLiterally)
{
    PatientRecord a = examplePatient("MRN-100");
    a.familyName = "Smith";
    PatientRecord b = examplePatient("MRN-200");
    b.givenName = "Joan";
    b.familyName = "Blacksmith";
    PatientRecord c = examplePatient("100%_X");
    c.familyName = "Jones";
    for (const PatientRecord& p : {a, b, c}) {
        db_->patients().add(therapist_, p);
    }
    EXPECT_EQ(db_->patients().search(therapist_, {"smith", false}).size(), 2u);
    EXPECT_EQ(db_->patients().search(therapist_, {"JOAN", false}).size(), 1u);
    EXPECT_EQ(db_->patients().search(therapist_, {"100", false}).size(), 2u);
    EXPECT_EQ(db_->patients().search(therapist_, {"100%", false}).size(), 1u) << "% is literal";
    EXPECT_EQ(db_->patients().search(therapist_, {"_", false}).size(), 1u) << "_ is literal";
    EXPECT_EQ(db_->patients().search(therapist_, {"' OR 1=1 --", false}).size(), 0u);
}

TEST_P(PatientRepositoryTest, ArchivedPatientsAreHiddenButKept)
{
    db_->patients().add(therapist_, examplePatient("MRN-1"));
    db_->patients().add(therapist_, examplePatient("MRN-2"));
    db_->patients().archive(therapist_, "MRN-1");
    const auto active = db_->patients().search(therapist_, {});
    ASSERT_EQ(active.size(), 1u);
    EXPECT_EQ(active[0].mrn, "MRN-2");
    EXPECT_EQ(db_->patients().search(therapist_, {"", true}).size(), 2u);
    EXPECT_TRUE(db_->patients().get(therapist_, "MRN-1").archived);
    EXPECT_THROW(db_->patients().archive(therapist_, "MRN-NONE"), DatabaseError);
}

TEST_P(PatientRepositoryTest, UpdateChangesTheRecordAndIsAudited)
{
    PatientRecord p = examplePatient("MRN-U");
    p.id = db_->patients().add(therapist_, p);
    p.bodyMassKg = 70.25;
    p.notes = "after surgery";
    db_->patients().update(therapist_, p);
    const PatientRecord r = db_->patients().get(therapist_, "MRN-U");
    EXPECT_EQ(r.bodyMassKg, 70.25);
    EXPECT_EQ(r.notes, "after surgery");
    const Actor admin = login(*db_, "admin", test::kAdminPassword);
    bool audited = false;
    for (const AuditEntry& e : db_->audit().entries(admin, 1, 10000)) {
        audited = audited ||
            (e.action == "update" && e.objectType == "patient" &&
                e.objectId == std::to_string(p.id));
    }
    EXPECT_TRUE(audited);
}

TEST_P(PatientRepositoryTest, ResearchersSeeOnlyPseudonyms)
{
    db_->patients().add(therapist_, examplePatient("MRN-R"));
    const Actor researcher = login(*db_, "researcher", test::kResearcherPassword);
    const auto list = db_->patients().search(researcher, {});
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].mrn.rfind("P", 0), 0u);
    EXPECT_TRUE(list[0].givenName.empty());
    EXPECT_THROW(db_->patients().search(researcher, {"Ana", false}), DatabaseError);
}

GENU_DATABASE_TEST_SUITE(PatientRepositoryTest);

} // namespace
} // namespace genu::database
