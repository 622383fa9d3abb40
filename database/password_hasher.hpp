#pragma once

#include <string>

namespace genu::database {

// How expensive argon2id is. Interactive: libsodium's interactive limits (64 MiB, a fraction of a
// second), the product's setting. Minimum: libsodium's minimum, for tests that log in many times.
enum class PasswordCost { Interactive, Minimum };

// argon2id password hashes (libsodium crypto_pwhash_str): the salt and the cost are inside the
// returned string, so verification needs nothing else and old hashes stay valid when cost changes.
class PasswordHasher {
public:
    explicit PasswordHasher(PasswordCost cost = PasswordCost::Interactive);
    std::string hash(const std::string& password) const;
    bool verify(const std::string& hash, const std::string& password) const noexcept;

private:
    unsigned long long opsLimit_;
    std::size_t memLimit_;
};

// Minimum password rules: long enough, valid text. Throws a Validation error naming "password".
void checkPasswordStrength(const std::string& password);

// BLAKE2b-256 of DATA as 64 lowercase hex digits (libsodium crypto_generichash).
std::string blake2bHex(const std::string& data);

} // namespace genu::database
