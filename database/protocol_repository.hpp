#pragma once

#include "core/clinical/protocol_version.hpp"
#include "database/access_control.hpp"
#include "database/audit_log.hpp"
#include "database/connection.hpp"

#include <string>
#include <vector>

namespace genu::database {

using clinical::ProtocolOrigin;
using clinical::ProtocolVersion;

// Protocols: the shipped templates (resources/protocols/) are installed by installTemplates() after
// every migration; clinics save their own protocols, each change a new version. A template is
// never changed by a clinic (save a copy under a new name).
class ProtocolRepository {
public:
    ProtocolRepository(Connection& connection, AuditLog& audit)
        : connection_(connection), audit_(audit)
    {
    }

    // Adds missing templates and a new version of any template whose shipped text changed. Returns
    // how many versions were added. Call inside no transaction (it makes its own).
    int installTemplates();

    // The newest version of every protocol, by name.
    std::vector<ProtocolVersion> list(const Actor& actor);
    std::vector<ProtocolVersion> versions(const Actor& actor, const std::string& name);
    ProtocolVersion latest(const Actor& actor, const std::string& name);
    ProtocolVersion byId(const Actor& actor, std::int64_t versionId);
    // A clinic protocol: creates it (version 1) or adds its next version. Returns the new version.
    ProtocolVersion save(const Actor& actor, const ProtocolVersion& protocol);

private:
    std::int64_t addVersion(std::int64_t protocolId, int version, const ProtocolVersion& p,
        std::optional<std::int64_t> createdBy);

    Connection& connection_;
    AuditLog& audit_;
};

// Parses and checks one template file's text (JSON: name, exercise, mode, estimator, parameters).
// Throws a Validation error naming the field.
ProtocolVersion parseProtocolTemplate(const std::string& json);
void validateProtocol(const ProtocolVersion& protocol);

} // namespace genu::database
