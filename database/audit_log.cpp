#include "database/audit_log.hpp"

#include "database/password_hasher.hpp"
#include "database/text_field.hpp"

#include <QString>

namespace genu::database {

namespace {

// Text that is not valid UTF-8 (a hostile login name) is recorded as hex, never dropped.
std::string printable(const std::string& text)
{
    if (isValidUtf8(text) && text.find('\0') == std::string::npos) {
        return text;
    }
    static const char* kHex = "0123456789abcdef";
    std::string out = "hex:";
    for (const char c : text) {
        const auto b = static_cast<unsigned char>(c);
        out.push_back(kHex[b >> 4]);
        out.push_back(kHex[b & 15]);
    }
    return out;
}

void field(std::string& out, const std::string& value)
{
    // Length-prefixed, so that moving text between fields changes the hash.
    out += std::to_string(value.size());
    out += ':';
    out += value;
    out += '\n';
}

const QString kSelectEntries = QStringLiteral("SELECT seq, at, user_id, user_name, action, "
                                              "object_type, object_id, detail, previous_hash, hash "
                                              "FROM audit_log WHERE seq >= ? ORDER BY seq LIMIT ?");

AuditEntry readEntry(const Query& q)
{
    AuditEntry e;
    e.seq = q.integer(0);
    e.at = q.text(1);
    if (!q.isNull(2)) {
        e.userId = q.integer(2);
    }
    e.userName = q.text(3);
    e.action = q.text(4);
    e.objectType = q.text(5);
    e.objectId = q.text(6);
    e.detail = q.text(7);
    e.previousHash = q.text(8);
    e.hash = q.text(9);
    return e;
}

} // namespace

std::string AuditLog::entryHash(const AuditEntry& e)
{
    std::string text;
    field(text, e.previousHash);
    field(text, std::to_string(e.seq));
    field(text, e.at);
    field(text, e.userId ? std::to_string(*e.userId) : std::string());
    field(text, e.userName);
    field(text, e.action);
    field(text, e.objectType);
    field(text, e.objectId);
    field(text, e.detail);
    return blake2bHex(text);
}

void AuditLog::append(const AuditSubject& who, const std::string& action,
    const std::string& objectType, const std::string& objectId, const std::string& detail)
{
    if (connection_.driver() == Driver::Postgresql) {
        // One writer at a time across workstations, so that the chain has no forks; held to commit.
        connection_.execute(
            QStringLiteral("LOCK TABLE audit_log IN EXCLUSIVE MODE"), "locking the audit trail");
    }
    AuditEntry e;
    {
        Query last(connection_,
            QStringLiteral("SELECT seq, hash FROM audit_log ORDER BY seq DESC LIMIT 1"));
        last.exec("reading the end of the audit trail");
        if (last.next()) {
            e.seq = last.integer(0) + 1;
            e.previousHash = last.text(1);
        } else {
            e.seq = 1;
            e.previousHash = kGenesisHash;
        }
    }
    e.at = utcNow();
    e.userId = who.userId;
    e.userName = printable(who.name);
    e.action = action;
    e.objectType = objectType;
    e.objectId = printable(objectId);
    e.detail = printable(detail);
    e.hash = entryHash(e);
    Query insert(connection_,
        QStringLiteral(
            "INSERT INTO audit_log (seq, at, user_id, user_name, action, object_type, "
            "object_id, detail, previous_hash, hash) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"));
    insert.bind(e.seq)
        .bind(e.at)
        .bind(e.userId)
        .bind(e.userName)
        .bind(e.action)
        .bind(e.objectType)
        .bind(e.objectId)
        .bind(e.detail)
        .bind(e.previousHash)
        .bind(e.hash)
        .exec("appending to the audit trail");
}

std::vector<AuditEntry> AuditLog::entries(const Actor& actor, std::int64_t from, std::int64_t limit)
{
    requirePermission(actor, Permission::ViewAudit, "read the audit trail");
    std::vector<AuditEntry> out;
    {
        Transaction tx(connection_, TransactionKind::Write);
        Query q(connection_, kSelectEntries);
        q.bind(from).bind(limit).exec("reading the audit trail");
        while (q.next()) {
            out.push_back(readEntry(q));
        }
        q.finish();
        append(AuditSubject::of(actor), "view", "audit", std::to_string(from),
            std::to_string(out.size()) + " entries");
        tx.commit();
    }
    return out;
}

AuditVerification AuditLog::verifyChain()
{
    AuditVerification result;
    std::string previous = kGenesisHash;
    std::int64_t expectedSeq = 1;
    const std::int64_t page = 5000;
    for (;;) {
        Query q(connection_, kSelectEntries);
        q.bind(expectedSeq).bind(page).exec("reading the audit trail");
        std::int64_t read = 0;
        while (q.next()) {
            ++read;
            const AuditEntry e = readEntry(q);
            std::string problem;
            if (e.seq != expectedSeq) {
                problem = "entry " + std::to_string(expectedSeq) + " is missing";
            } else if (e.previousHash != previous) {
                problem = "entry " + std::to_string(e.seq) +
                    " does not follow its predecessor (removed or reordered entries)";
            } else if (entryHash(e) != e.hash) {
                problem = "entry " + std::to_string(e.seq) + " was changed after it was written";
            }
            if (!problem.empty()) {
                result.intact = false;
                result.firstBadSeq = e.seq != expectedSeq ? expectedSeq : e.seq;
                result.problem = problem;
                return result;
            }
            previous = e.hash;
            ++expectedSeq;
            ++result.entries;
        }
        if (read < page) {
            break;
        }
    }
    // A gap at the start (seq 1 removed) shows as entries that begin later.
    Query count(connection_, QStringLiteral("SELECT count(*) FROM audit_log"));
    count.exec("counting the audit trail");
    count.next();
    if (count.integer(0) != result.entries) {
        result.intact = false;
        result.firstBadSeq = expectedSeq;
        result.problem = "entry " + std::to_string(expectedSeq) + " is missing";
    }
    return result;
}

AuditVerification AuditLog::verify(const Actor& actor)
{
    requirePermission(actor, Permission::ViewAudit, "verify the audit trail");
    const AuditVerification result = verifyChain();
    Transaction tx(connection_, TransactionKind::Write);
    append(
        AuditSubject::of(actor), "verify", "audit", "", result.intact ? "intact" : result.problem);
    tx.commit();
    return result;
}

} // namespace genu::database
