#include "database/text_field.hpp"

#include "database/database_error.hpp"

#include <cstdint>

namespace genu::database {

bool isValidUtf8(std::string_view text) noexcept
{
    std::size_t i = 0;
    const std::size_t n = text.size();
    while (i < n) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            ++i;
            continue;
        }
        std::size_t length = 0;
        std::uint32_t code = 0;
        if (c >= 0xC2 && c <= 0xDF) {
            length = 2;
            code = c & 0x1Fu;
        } else if (c >= 0xE0 && c <= 0xEF) {
            length = 3;
            code = c & 0x0Fu;
        } else if (c >= 0xF0 && c <= 0xF4) {
            length = 4;
            code = c & 0x07u;
        } else {
            return false;
        }
        if (i + length > n) {
            return false;
        }
        for (std::size_t k = 1; k < length; ++k) {
            const auto d = static_cast<unsigned char>(text[i + k]);
            if ((d & 0xC0u) != 0x80u) {
                return false;
            }
            code = (code << 6) | (d & 0x3Fu);
        }
        // Overlong forms, UTF-16 surrogates and code points beyond Unicode are not UTF-8.
        if ((length == 3 && code < 0x800) || (length == 4 && code < 0x10000) || code > 0x10FFFF ||
            (code >= 0xD800 && code <= 0xDFFF)) {
            return false;
        }
        i += length;
    }
    return true;
}

void checkTextField(
    const std::string& field, std::string_view text, std::size_t maxBytes, Presence presence)
{
    if (presence == Presence::Required && text.empty()) {
        throw validationError(field, "is required");
    }
    if (text.size() > maxBytes) {
        throw validationError(field,
            "is " + std::to_string(text.size()) + " bytes long; at most " +
                std::to_string(maxBytes) + " are allowed");
    }
    if (!isValidUtf8(text)) {
        throw validationError(field, "is not valid UTF-8 text");
    }
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
            throw validationError(
                field, c == 0 ? "contains a NUL character" : "contains a control character");
        }
    }
}

} // namespace genu::database
