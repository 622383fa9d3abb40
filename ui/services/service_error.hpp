#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace genu::ui {

// What a service refused or failed to do, in words for the clinician. field names the form field
// at fault (the names of core/clinical records, e.g. "mrn", "birth"); empty when the whole request
// failed. Pages show the message next to that field, or in the page's message bar.
class ServiceError : public std::runtime_error {
public:
    ServiceError(std::string field, const std::string& message)
        : std::runtime_error(message), field_(std::move(field))
    {
    }
    explicit ServiceError(const std::string& message) : std::runtime_error(message) { }

    const std::string& field() const noexcept { return field_; }

private:
    std::string field_;
};

} // namespace genu::ui
