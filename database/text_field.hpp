#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace genu::database {

// Text stored in the database is kept byte for byte, so it must be valid UTF-8 (the drivers would
// otherwise replace bytes silently) and free of NUL (PostgreSQL cannot store it in text).
bool isValidUtf8(std::string_view text) noexcept;

// Throws a Validation error naming FIELD when TEXT is not valid UTF-8, contains NUL or control
// characters other than tab and newline, is longer than maxBytes, or is empty while required.
enum class Presence { Required, Optional };
void checkTextField(
    const std::string& field, std::string_view text, std::size_t maxBytes, Presence presence);

// Limits: names and identifiers are short; free text (diagnosis, notes, annotations) may be long.
inline constexpr std::size_t kMaxNameBytes = 256;
inline constexpr std::size_t kMaxFreeTextBytes = 65536;

} // namespace genu::database
