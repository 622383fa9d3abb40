#include "hardware/thread_name.hpp"

#include <pthread.h>

#include <algorithm>
#include <cstring>

namespace genu::hardware {

bool setCurrentThreadName(std::string_view name) noexcept
{
    // pthread_setname_np refuses (ERANGE) rather than cuts a name that does not fit.
    std::array<char, kMaxThreadNameLength + 1> cut{};
    const std::size_t n = std::min(name.size(), kMaxThreadNameLength);
    std::copy_n(name.data(), n, cut.data());
    return pthread_setname_np(pthread_self(), cut.data()) == 0;
}

std::string currentThreadName()
{
    std::array<char, kMaxThreadNameLength + 1> name{};
    if (pthread_getname_np(pthread_self(), name.data(), name.size()) != 0) {
        return {};
    }
    return std::string(name.data());
}

ScopedThreadName::ScopedThreadName(std::string_view name) noexcept
{
    if (pthread_getname_np(pthread_self(), previous_.data(), previous_.size()) == 0) {
        applied_ = setCurrentThreadName(name);
    }
}

ScopedThreadName::~ScopedThreadName()
{
    if (applied_) {
        pthread_setname_np(pthread_self(), previous_.data());
    }
}

} // namespace genu::hardware
