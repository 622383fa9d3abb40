#pragma once

#include <stdexcept>
#include <string>

namespace genu::database {

// Why a database operation failed. The GUI and the CLI choose their reaction (and exit code) by
// kind; the message is one line meant for the user and never contains a password.
enum class ErrorKind {
    Missing,              // the SQLite file does not exist
    Corrupt,              // not an SQLite file, or SQLite reports corruption
    ReadOnly,             // no write access to the file or its folder
    Locked,               // another program holds the database longer than the busy timeout
    Connection,           // the server cannot be reached or refused the login
    NotInitialised,       // no Genu schema (run `genu-cli db init`)
    AlreadyInitialised,   // `db init` on a database that has the schema
    SchemaOutdated,       // older schema: run `genu-cli db migrate`
    SchemaTooNew,         // written by a newer Genu
    Validation,           // a field value is refused (field() names it)
    PermissionDenied,     // the user's role does not allow the operation
    AuthenticationFailed, // unknown user or wrong password
    AccountLocked,        // too many failed logins
    NotFound,             // no such patient, protocol, session or user
    Query,                // any other SQL failure
};

class DatabaseError : public std::runtime_error {
public:
    DatabaseError(ErrorKind kind, const std::string& message, std::string field = {})
        : std::runtime_error(message), kind_(kind), field_(std::move(field))
    {
    }
    ErrorKind kind() const noexcept { return kind_; }
    // The field a Validation error is about (e.g. "mrn", "body_mass_kg"); empty otherwise.
    const std::string& field() const noexcept { return field_; }

private:
    ErrorKind kind_;
    std::string field_;
};

// A Validation error: "FIELD: MESSAGE".
inline DatabaseError validationError(const std::string& field, const std::string& message)
{
    return DatabaseError(ErrorKind::Validation, field + ": " + message, field);
}

} // namespace genu::database
