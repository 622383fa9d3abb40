#include "database/connection_settings.hpp"

#include "database/database_error.hpp"

#include <cctype>
#include <charconv>
#include <cstdlib>

namespace genu::database {

namespace {

std::string percentDecode(const std::string& text, const std::string& url)
{
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '%') {
            int value = 0;
            if (i + 2 >= text.size()) {
                throw DatabaseError(
                    ErrorKind::Connection, "malformed database URL '" + url + "': bad % escape");
            }
            const auto [ptr, ec] =
                std::from_chars(text.data() + i + 1, text.data() + i + 3, value, 16);
            if (ec != std::errc() || ptr != text.data() + i + 3) {
                throw DatabaseError(
                    ErrorKind::Connection, "malformed database URL '" + url + "': bad % escape");
            }
            out.push_back(static_cast<char>(value));
            i += 2;
        } else {
            out.push_back(text[i]);
        }
    }
    return out;
}

} // namespace

ConnectionSettings ConnectionSettings::fromUrl(const std::string& url)
{
    ConnectionSettings s;
    std::string rest;
    for (const char* scheme : {"postgresql://", "postgres://"}) {
        const std::string prefix(scheme);
        if (url.rfind(prefix, 0) == 0) {
            rest = url.substr(prefix.size());
            s.driver = Driver::Postgresql;
        }
    }
    if (s.driver == Driver::Sqlite) {
        if (url.empty()) {
            throw DatabaseError(ErrorKind::Connection, "empty database path");
        }
        s.path = url;
        return s;
    }
    // Shown in errors with the password masked.
    std::string shown = url;
    std::string query;
    if (const auto q = rest.find('?'); q != std::string::npos) {
        query = rest.substr(q + 1);
        rest = rest.substr(0, q);
    }
    std::string authority = rest;
    if (const auto slash = rest.find('/'); slash != std::string::npos) {
        authority = rest.substr(0, slash);
        s.database = percentDecode(rest.substr(slash + 1), shown);
    }
    if (const auto at = authority.rfind('@'); at != std::string::npos) {
        const std::string userInfo = authority.substr(0, at);
        authority = authority.substr(at + 1);
        if (const auto colon = userInfo.find(':'); colon != std::string::npos) {
            s.user = percentDecode(userInfo.substr(0, colon), "postgresql://...");
            s.password = percentDecode(userInfo.substr(colon + 1), "postgresql://...");
            shown = "postgresql://" + s.user + ":***@" + authority + "/" + s.database;
        } else {
            s.user = percentDecode(userInfo, shown);
        }
    }
    if (const auto colon = authority.rfind(':');
        colon != std::string::npos && authority.find(']') == std::string::npos) {
        const std::string port = authority.substr(colon + 1);
        authority = authority.substr(0, colon);
        const auto [ptr, ec] = std::from_chars(port.data(), port.data() + port.size(), s.port);
        if (ec != std::errc() || ptr != port.data() + port.size() || s.port <= 0 ||
            s.port > 65535) {
            throw DatabaseError(ErrorKind::Connection,
                "malformed database URL '" + shown + "': bad port '" + port + "'");
        }
    }
    s.host = percentDecode(authority, shown);
    std::size_t start = 0;
    while (start < query.size()) {
        std::size_t end = query.find('&', start);
        if (end == std::string::npos) {
            end = query.size();
        }
        const std::string pair = query.substr(start, end - start);
        start = end + 1;
        if (pair.empty()) {
            continue;
        }
        const auto eq = pair.find('=');
        if (eq == std::string::npos || eq == 0) {
            throw DatabaseError(ErrorKind::Connection,
                "malformed database URL '" + shown + "': option '" + pair + "' is not key=value");
        }
        const std::string key = pair.substr(0, eq);
        const std::string value = percentDecode(pair.substr(eq + 1), shown);
        for (const char c : key) {
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') {
                throw DatabaseError(ErrorKind::Connection,
                    "malformed database URL '" + shown + "': bad option name '" + key + "'");
            }
        }
        if (value.find(';') != std::string::npos) {
            throw DatabaseError(ErrorKind::Connection,
                "malformed database URL '" + shown + "': option '" + key + "' may not contain ';'");
        }
        if (key == "host") {
            s.host = value;
        } else if (key == "port") {
            s.port = std::atoi(value.c_str());
        } else if (key == "user") {
            s.user = value;
        } else if (key == "dbname") {
            s.database = value;
        } else {
            s.options += (s.options.empty() ? "" : ";") + key + "=" + value;
        }
    }
    if (s.database.empty()) {
        throw DatabaseError(ErrorKind::Connection,
            "database URL '" + shown + "' names no database (postgresql://host/DATABASE)");
    }
    return s;
}

std::string ConnectionSettings::describe() const
{
    if (driver == Driver::Sqlite) {
        return path;
    }
    std::string text = "postgresql://";
    if (!user.empty()) {
        text += user + (password.empty() ? "" : ":***") + "@";
    }
    text += host;
    if (port != 0) {
        text += ":" + std::to_string(port);
    }
    return text + "/" + database;
}

} // namespace genu::database
