#include "core/clinical/session_record.hpp"

namespace genu::clinical {

namespace {

const SessionStatus kStatuses[] = {SessionStatus::Running, SessionStatus::Completed,
    SessionStatus::Stopped, SessionStatus::Aborted, SessionStatus::Interrupted};

} // namespace

std::string statusName(SessionStatus status)
{
    switch (status) {
    case SessionStatus::Running:
        return "running";
    case SessionStatus::Completed:
        return "completed";
    case SessionStatus::Stopped:
        return "stopped";
    case SessionStatus::Aborted:
        return "aborted";
    case SessionStatus::Interrupted:
        return "interrupted";
    }
    return "interrupted";
}

std::optional<SessionStatus> statusFromName(const std::string& name)
{
    for (const SessionStatus s : kStatuses) {
        if (statusName(s) == name) {
            return s;
        }
    }
    return std::nullopt;
}

} // namespace genu::clinical
