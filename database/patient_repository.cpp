#include "database/patient_repository.hpp"

#include "database/qt_text.hpp"
#include "database/text_field.hpp"

#include <QDate>

#include <cmath>
#include <cstdio>

namespace genu::database {

namespace {

const QString kColumns = QStringLiteral(
    "id, mrn, given_name, family_name, birth_date, sex, affected_side, diagnosis, "
    "diagnosis_category, body_mass_kg, "
    "height_m, tibia_length_m, foot_length_m, notes, consent, archived, created_at, updated_at");

PatientRecord readPatient(const Query& q)
{
    PatientRecord p;
    p.id = q.integer(0);
    p.mrn = q.text(1);
    p.givenName = q.text(2);
    p.familyName = q.text(3);
    p.birthDate = q.text(4);
    p.sex = q.text(5);
    p.affectedSide = q.text(6);
    p.diagnosis = q.text(7);
    p.diagnosisCategory = q.text(8);
    p.bodyMassKg = q.optionalReal(9);
    p.heightM = q.optionalReal(10);
    p.tibiaLengthM = q.optionalReal(11);
    p.footLengthM = q.optionalReal(12);
    p.notes = q.text(13);
    p.consent = q.integer(14) != 0;
    p.archived = q.integer(15) != 0;
    p.createdAt = q.text(16);
    p.updatedAt = q.text(17);
    return p;
}

PatientRecord pseudonymised(PatientRecord p)
{
    p.mrn = PatientRepository::pseudonym(p.id);
    p.givenName.clear();
    p.familyName.clear();
    p.birthDate = p.birthDate.substr(0, 4);
    p.notes.clear();
    return p;
}

void checkRange(const std::string& field, const std::optional<double>& value, double low,
    double high, const std::string& unit)
{
    if (!value) {
        return;
    }
    if (!std::isfinite(*value) || *value < low || *value > high) {
        char text[160];
        std::snprintf(text, sizeof text, "%g %s is outside %g-%g %s", *value, unit.c_str(), low,
            high, unit.c_str());
        throw validationError(field, text);
    }
}

void checkChoice(
    const std::string& field, const std::string& value, std::initializer_list<const char*> allowed)
{
    std::string list;
    for (const char* a : allowed) {
        if (value == a) {
            return;
        }
        list += (list.empty() ? "" : ", ") + std::string(a);
    }
    throw validationError(
        field, "'" + (isValidUtf8(value) ? value : std::string("?")) + "' is not one of " + list);
}

std::string likePattern(const std::string& text)
{
    std::string out = "%";
    for (const char c : text) {
        if (c == '%' || c == '_' || c == '\\') {
            out.push_back('\\');
        }
        out.push_back(c);
    }
    return out + "%";
}

} // namespace

void validatePatient(const PatientRecord& p, const std::string& today)
{
    checkTextField("mrn", p.mrn, 64, Presence::Required);
    checkTextField("given", p.givenName, kMaxNameBytes, Presence::Required);
    checkTextField("family", p.familyName, kMaxNameBytes, Presence::Required);
    checkTextField("birth", p.birthDate, 10, Presence::Required);
    const QDate birth = QDate::fromString(toQt(p.birthDate), Qt::ISODate);
    if (p.birthDate.size() != 10 || !birth.isValid()) {
        throw validationError("birth", "'" + p.birthDate + "' is not a date YYYY-MM-DD");
    }
    if (p.birthDate > today) {
        throw validationError("birth", p.birthDate + " is in the future");
    }
    if (birth.year() < 1900) {
        throw validationError("birth", p.birthDate + " is before 1900");
    }
    checkChoice("sex", p.sex, {"f", "m", "x"});
    checkChoice("side", p.affectedSide, {"left", "right"});
    checkTextField("diagnosis", p.diagnosis, kMaxFreeTextBytes, Presence::Optional);
    checkChoice("diagnosis_category", p.diagnosisCategory,
        {"acl-deficient", "post-reconstruction", "other"});
    checkRange("body_mass_kg", p.bodyMassKg, 20.0, 250.0, "kg");
    checkRange("height_m", p.heightM, 0.5, 2.5, "m");
    checkRange("tibia_length_m", p.tibiaLengthM, 0.15, 0.7, "m");
    checkRange("foot_length_m", p.footLengthM, 0.1, 0.4, "m");
    checkTextField("notes", p.notes, kMaxFreeTextBytes, Presence::Optional);
}

std::string PatientRepository::pseudonym(std::int64_t id)
{
    char text[32];
    std::snprintf(text, sizeof text, "P%06lld", static_cast<long long>(id));
    return text;
}

void PatientRepository::checkMrnFree(const std::string& mrn, std::int64_t exceptId)
{
    Query q(connection_, QStringLiteral("SELECT count(*) FROM patients WHERE mrn = ? AND id <> ?"));
    q.bind(mrn).bind(exceptId).exec("looking up a record number");
    q.next();
    if (q.integer(0) > 0) {
        throw validationError("mrn", "a patient with record number '" + mrn + "' already exists");
    }
}

namespace {

// The record's columns from mrn to consent, in the order the INSERT and the UPDATE list them.
Query& bindRecord(Query& q, const PatientRecord& p)
{
    return q.bind(p.mrn)
        .bind(p.givenName)
        .bind(p.familyName)
        .bind(p.birthDate)
        .bind(p.sex)
        .bind(p.affectedSide)
        .bind(p.diagnosis)
        .bind(p.diagnosisCategory)
        .bind(p.bodyMassKg)
        .bind(p.heightM)
        .bind(p.tibiaLengthM)
        .bind(p.footLengthM)
        .bind(p.notes)
        .bind(p.consent ? 1 : 0);
}

} // namespace

std::int64_t PatientRepository::add(const Actor& actor, const PatientRecord& p)
{
    requirePermission(actor, Permission::EditClinical, "add patients");
    validatePatient(p, utcNow().substr(0, 10));
    Transaction tx(connection_, TransactionKind::Write);
    checkMrnFree(p.mrn, 0);
    const std::string now = utcNow();
    Query q(connection_,
        QStringLiteral(
            "INSERT INTO patients (mrn, given_name, family_name, birth_date, sex, affected_side, "
            "diagnosis, diagnosis_category, body_mass_kg, height_m, tibia_length_m, foot_length_m, "
            "notes, consent, archived, created_at, updated_at) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, 0, ?, ?) RETURNING id"));
    bindRecord(q, p).bind(now).bind(now);
    const std::int64_t id = q.execReturningId("adding a patient");
    audit_.append(AuditSubject::of(actor), "create", "patient", std::to_string(id), "mrn " + p.mrn);
    tx.commit();
    return id;
}

void PatientRepository::update(const Actor& actor, const PatientRecord& p)
{
    requirePermission(actor, Permission::EditClinical, "change patients");
    validatePatient(p, utcNow().substr(0, 10));
    Transaction tx(connection_, TransactionKind::Write);
    checkMrnFree(p.mrn, p.id);
    Query q(connection_,
        QStringLiteral("UPDATE patients SET mrn = ?, given_name = ?, family_name = ?, birth_date = "
                       "?, sex = ?, "
                       "affected_side = ?, diagnosis = ?, diagnosis_category = ?, body_mass_kg = "
                       "?, height_m = ?, "
                       "tibia_length_m = ?, foot_length_m = ?, notes = ?, consent = ?, updated_at "
                       "= ? WHERE id = ?"));
    bindRecord(q, p).bind(utcNow()).bind(p.id).exec("changing a patient");
    if (q.rowsAffected() != 1) {
        throw DatabaseError(ErrorKind::NotFound, "no patient with id " + std::to_string(p.id));
    }
    audit_.append(
        AuditSubject::of(actor), "update", "patient", std::to_string(p.id), "mrn " + p.mrn);
    tx.commit();
}

PatientRecord PatientRepository::getById(const Actor& actor, std::int64_t id)
{
    requirePermission(actor, Permission::ViewPseudonymised, "view patients");
    Transaction tx(connection_, TransactionKind::Write);
    PatientRecord p;
    {
        Query q(connection_,
            QStringLiteral("SELECT ") + kColumns + QStringLiteral(" FROM patients WHERE id = ?"));
        q.bind(id).exec("reading a patient");
        if (!q.next()) {
            throw DatabaseError(ErrorKind::NotFound, "no patient with id " + std::to_string(id));
        }
        p = readPatient(q);
    }
    audit_.append(AuditSubject::of(actor), "view", "patient", std::to_string(p.id), "");
    tx.commit();
    return allows(actor.role, Permission::ViewIdentified) ? p : pseudonymised(p);
}

PatientRecord PatientRepository::get(const Actor& actor, const std::string& mrn)
{
    requirePermission(actor, Permission::ViewIdentified, "look patients up by record number");
    std::int64_t id = 0;
    {
        Query q(connection_, QStringLiteral("SELECT id FROM patients WHERE mrn = ?"));
        q.bind(mrn).exec("looking up a patient");
        if (!q.next()) {
            throw DatabaseError(ErrorKind::NotFound, "no patient with record number '" + mrn + "'");
        }
        id = q.integer(0);
    }
    return getById(actor, id);
}

std::vector<PatientRecord> PatientRepository::search(const Actor& actor, const PatientQuery& query)
{
    requirePermission(actor, Permission::ViewPseudonymised, "list patients");
    const bool identified = allows(actor.role, Permission::ViewIdentified);
    checkTextField("search", query.text, kMaxNameBytes, Presence::Optional);
    if (!identified && !query.text.empty()) {
        throw DatabaseError(ErrorKind::PermissionDenied,
            "user '" + actor.name + "' (" + roleName(actor.role) +
                ") may not search patients by name or record number");
    }
    QString sql =
        QStringLiteral("SELECT ") + kColumns + QStringLiteral(" FROM patients WHERE 1 = 1");
    if (!query.includeArchived) {
        sql += QStringLiteral(" AND archived = 0");
    }
    if (!query.text.empty()) {
        sql += QStringLiteral(" AND (lower(mrn) LIKE lower(?) ESCAPE '\\' OR lower(given_name) "
                              "LIKE lower(?) ESCAPE '\\' "
                              "OR lower(family_name) LIKE lower(?) ESCAPE '\\')");
    }
    sql += QStringLiteral(" ORDER BY family_name, given_name, id");
    std::vector<PatientRecord> out;
    Transaction tx(connection_, TransactionKind::Write);
    {
        Query q(connection_, sql);
        if (!query.text.empty()) {
            const std::string pattern = likePattern(query.text);
            q.bind(pattern).bind(pattern).bind(pattern);
        }
        q.exec("searching patients");
        while (q.next()) {
            out.push_back(identified ? readPatient(q) : pseudonymised(readPatient(q)));
        }
    }
    audit_.append(AuditSubject::of(actor), "view", "patient", "",
        "list: " + std::to_string(out.size()) + " patients" +
            (query.text.empty() ? "" : ", search '" + query.text + "'"));
    tx.commit();
    return out;
}

void PatientRepository::archive(const Actor& actor, const std::string& mrn)
{
    requirePermission(actor, Permission::EditClinical, "archive patients");
    Transaction tx(connection_, TransactionKind::Write);
    Query q(connection_,
        QStringLiteral("UPDATE patients SET archived = 1, updated_at = ? WHERE mrn = ?"));
    q.bind(utcNow()).bind(mrn).exec("archiving a patient");
    if (q.rowsAffected() != 1) {
        throw DatabaseError(ErrorKind::NotFound, "no patient with record number '" + mrn + "'");
    }
    audit_.append(AuditSubject::of(actor), "archive", "patient", mrn, "");
    tx.commit();
}

} // namespace genu::database
