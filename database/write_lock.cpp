#include "database/write_lock.hpp"

namespace genu::database {

WriteLock::WriteLock(const ConnectionSettings& settings)
    : connection_(std::make_unique<Connection>(settings, OpenMode::Existing))
{
}

WriteLock::~WriteLock() { release(); }

void WriteLock::acquire()
{
    if (held_) {
        return;
    }
    if (connection_->driver() == Driver::Sqlite) {
        connection_->execute(QStringLiteral("BEGIN IMMEDIATE"), "taking the write lock");
    } else {
        connection_->execute(QStringLiteral("BEGIN"), "taking the write lock");
        connection_->execute(
            QStringLiteral("LOCK TABLE sample_chunks IN EXCLUSIVE MODE"), "taking the write lock");
    }
    held_ = true;
}

void WriteLock::release() noexcept
{
    if (!held_) {
        return;
    }
    try {
        connection_->execute(QStringLiteral("ROLLBACK"), "releasing the write lock");
    } catch (const DatabaseError&) {
        // The connection is closed with the lock anyway when it goes.
    }
    held_ = false;
}

} // namespace genu::database
