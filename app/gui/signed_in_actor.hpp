#pragma once

#include "database/access_control.hpp"
#include "ui/services/service_error.hpp"

#include <optional>
#include <utility>

namespace genu::gui {

// Who is signed in to the GUI. Every service adapter passes this actor to the repositories, so
// that the role checks and the audit trail are the same as for the CLI.
class SignedInActor {
public:
    void signIn(database::Actor actor) { actor_ = std::move(actor); }
    void signOut() noexcept { actor_.reset(); }
    bool signedIn() const noexcept { return actor_.has_value(); }

    const database::Actor& actor() const
    {
        if (!actor_) {
            throw ui::ServiceError("nobody is signed in");
        }
        return *actor_;
    }

private:
    std::optional<database::Actor> actor_;
};

} // namespace genu::gui
