#include "database/password_hasher.hpp"

#include "database/database_error.hpp"
#include "database/text_field.hpp"

#include <sodium.h>

#include <stdexcept>

namespace genu::database {

namespace {

void initialiseSodium()
{
    // Idempotent and thread-safe; fails only when no random source exists.
    if (sodium_init() < 0) {
        throw std::runtime_error("libsodium cannot be initialised (no random source)");
    }
}

} // namespace

PasswordHasher::PasswordHasher(PasswordCost cost)
    : opsLimit_(cost == PasswordCost::Interactive ? crypto_pwhash_OPSLIMIT_INTERACTIVE
                                                  : crypto_pwhash_OPSLIMIT_MIN),
      memLimit_(cost == PasswordCost::Interactive ? crypto_pwhash_MEMLIMIT_INTERACTIVE
                                                  : crypto_pwhash_MEMLIMIT_MIN)
{
    initialiseSodium();
}

std::string PasswordHasher::hash(const std::string& password) const
{
    char out[crypto_pwhash_STRBYTES] = {};
    if (crypto_pwhash_str_alg(out, password.data(), password.size(), opsLimit_, memLimit_,
            crypto_pwhash_ALG_ARGON2ID13) != 0) {
        throw std::runtime_error("argon2id hashing ran out of memory");
    }
    return std::string(out);
}

bool PasswordHasher::verify(const std::string& hash, const std::string& password) const noexcept
{
    return crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
}

void checkPasswordStrength(const std::string& password)
{
    checkTextField("password", password, 1024, Presence::Required);
    if (password.size() < 10) {
        throw validationError("password", "must be at least 10 characters long");
    }
}

std::string blake2bHex(const std::string& data)
{
    initialiseSodium();
    unsigned char digest[32];
    crypto_generichash(digest, sizeof digest, reinterpret_cast<const unsigned char*>(data.data()),
        data.size(), nullptr, 0);
    char hex[sizeof digest * 2 + 1];
    sodium_bin2hex(hex, sizeof hex, digest, sizeof digest);
    return std::string(hex);
}

} // namespace genu::database
