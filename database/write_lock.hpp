#pragma once

// Another program holding the clinic database's write lock (a backup, an administrator's client):
// while a WriteLock is held, every other connection's writes wait for it and fail with
// ErrorKind::Locked after their busy timeout, as a lost or unwritable disk does to the recorder
// (genu-cli session run --fault db-unwritable; the recorder's alarm and the exercise's hold are
// then what anyone can watch). SQLite: BEGIN IMMEDIATE; PostgreSQL: the recorder's table locked
// EXCLUSIVE in an open transaction. Released by release() or the destructor (rolled back).

#include "database/connection.hpp"

#include <memory>

namespace genu::database {

class WriteLock {
public:
    // Opens a connection of its own. Throws DatabaseError.
    explicit WriteLock(const ConnectionSettings& settings);
    ~WriteLock();
    WriteLock(const WriteLock&) = delete;
    WriteLock& operator=(const WriteLock&) = delete;

    // Takes the lock (waits up to the busy timeout for it). Throws DatabaseError.
    void acquire();
    void release() noexcept;
    bool held() const noexcept { return held_; }

private:
    std::unique_ptr<Connection> connection_;
    bool held_ = false;
};

} // namespace genu::database
