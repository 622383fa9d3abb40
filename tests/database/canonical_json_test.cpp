// The database's JSON texts are written by core/json since Qt's JSON classes left the database,
// app and ui layers. These tests hold the new code against Qt's (the test may use Qt): the stored
// protocol parameters must stay byte for byte what QJsonDocument::Compact wrote, so that a template
// installed by an older Genu still compares equal, and the exports must not change.

#include "core/json/json_value.hpp"
#include "core/json/json_writer.hpp"
#include "database/clinic_database.hpp"
#include "database/embedded_resources.hpp"
#include "database/json_text.hpp"
#include "database/protocol_repository.hpp"
#include "tests/database/support/database_fixture.hpp"
#include "tests/support/text_file.hpp"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace genu::database {
namespace {

QJsonDocument qtParse(const std::string& text)
{
    return QJsonDocument::fromJson(QByteArray(text.data(), static_cast<qsizetype>(text.size())));
}

std::string qtCompact(const QJsonDocument& doc)
{
    const QByteArray compact = doc.toJson(QJsonDocument::Compact);
    return std::string(compact.constData(), static_cast<std::size_t>(compact.size()));
}

// What parseProtocolTemplate stored as a template's parameters before core/json.
std::string qtTemplateParameters(std::string_view templateText)
{
    const QJsonObject o = qtParse(std::string(templateText)).object();
    return qtCompact(QJsonDocument(o.value(QStringLiteral("parameters")).toObject()));
}

// writeJsonText as it was over Qt's classes (database/json_text.cpp before core/json).
void qtWriteValue(json::JsonWriter& w, const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Bool:
        w.value(v.toBool());
        break;
    case QJsonValue::Double:
        w.value(v.toVariant().toReal());
        break;
    case QJsonValue::String:
        w.value(v.toString().toStdString());
        break;
    case QJsonValue::Array:
        w.beginArray();
        for (const QJsonValue& item : v.toArray()) {
            qtWriteValue(w, item);
        }
        w.endArray();
        break;
    case QJsonValue::Object: {
        const QJsonObject o = v.toObject();
        w.beginObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            w.key(it.key().toStdString());
            qtWriteValue(w, it.value());
        }
        w.endObject();
        break;
    }
    case QJsonValue::Null:
    case QJsonValue::Undefined:
        w.null();
        break;
    }
}

std::string qtWriteJsonText(const std::string& text)
{
    json::JsonWriter w;
    const QJsonDocument doc = qtParse(text);
    if (doc.isObject()) {
        qtWriteValue(w, doc.object());
    } else if (doc.isArray()) {
        qtWriteValue(w, doc.array());
    } else {
        w.null();
    }
    return w.str();
}

std::string writeJsonTextOf(const std::string& text)
{
    json::JsonWriter w;
    writeJsonText(w, text);
    return w.str();
}

// Random JSON documents, as text with random layout: numbers of every magnitude in the forms
// printf and to_chars write, strings with escapes, non-ASCII and characters above U+FFFF, keys
// that sort differently in UTF-8 and UTF-16.
class RandomDocument {
public:
    explicit RandomDocument(std::uint64_t seed, bool negativeZero = true)
        : rng_(seed), negativeZero_(negativeZero)
    {
    }

    std::string object()
    {
        std::string out;
        putObject(out, 0);
        return out;
    }

private:
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }

    void space(std::string& out)
    {
        static const char* kSpaces[] = {"", "", "", " ", "\n  ", "\t", "\r\n"};
        out += kSpaces[below(std::size(kSpaces))];
    }

    double number()
    {
        double v = 0.0;
        switch (below(6)) {
        case 0: {
            const std::uint64_t bits = rng_();
            std::memcpy(&v, &bits, sizeof v);
            if (!std::isfinite(v)) {
                v = 1.5;
            }
            break;
        }
        case 1:
            v = std::ldexp(static_cast<double>(below(1000000)), static_cast<int>(below(140)) - 70);
            break;
        case 2:
            v = static_cast<double>(below(100000)) *
                std::pow(10.0, static_cast<double>(static_cast<int>(below(60)) - 30));
            break;
        case 3:
            v = static_cast<double>(below(2000001)) /
                std::pow(10.0, static_cast<double>(below(12)));
            break;
        case 4:
            v = static_cast<double>(below(1000));
            break;
        default:
            v = std::round(static_cast<double>(rng_() >> 11) /
                    std::pow(10.0, static_cast<double>(below(16)))) *
                std::pow(10.0, static_cast<double>(below(8)));
        }
        if (below(2) == 0) {
            v = -v;
        }
        if (!negativeZero_ && v == 0.0) {
            v = 0.0;
        }
        return v;
    }

    void putNumber(std::string& out)
    {
        const double v = number();
        char buf[64];
        switch (below(7)) {
        case 0: {
            const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
            *end = '\0';
            break;
        }
        case 1:
            std::snprintf(buf, sizeof buf, "%.17g", v);
            break;
        case 2:
            std::snprintf(buf, sizeof buf, "%.3g", v);
            break;
        case 3:
            std::snprintf(buf, sizeof buf, "%.6e", v);
            break;
        case 4:
            std::snprintf(buf, sizeof buf, "%.1f", std::fmod(v, 1e15));
            break;
        case 5:
            std::snprintf(buf, sizeof buf, "%g", v);
            break;
        default:
            std::snprintf(buf, sizeof buf, "%.10E", v);
        }
        // A small negative number printed as -0.0 is a negative zero too.
        const char* text = buf;
        if (!negativeZero_ && buf[0] == '-' && std::strtod(buf, nullptr) == 0.0) {
            ++text;
        }
        out += text;
    }

    std::string string(std::size_t maxLength)
    {
        static const char* kPieces[] = {"a", "b", "Z", "_", "x_m", "0", " ", "\\\"", "\\\\", "/",
            "\\/", "\\b", "\\f", "\\n", "\\r", "\\t", "\\u0001", "\\u001f", "\\u007f", "\x7F",
            "\\u00e9", "\xC3\xA9", "\xE2\x80\xA8", "\\u2028", "\xF0\x9F\x98\x80", "\\ud83d\\ude00",
            "\xEF\xBF\xBF", "\\uffff", "\xEE\x80\x80", "\\uE000", "\\u0000"};
        std::string out = "\"";
        const std::size_t length = below(maxLength + 1);
        for (std::size_t i = 0; i < length; ++i) {
            out += kPieces[below(std::size(kPieces))];
        }
        return out + "\"";
    }

    void putValue(std::string& out, int depth)
    {
        const std::size_t kind = depth > 3 ? below(4) : below(7);
        switch (kind) {
        case 0:
        case 1:
            putNumber(out);
            break;
        case 2:
            out += string(6);
            break;
        case 3:
            out += std::array<const char*, 3>{"true", "false", "null"}[below(3)];
            break;
        case 4:
        case 5:
            putObject(out, depth + 1);
            break;
        default: {
            out += '[';
            const std::size_t n = below(5);
            for (std::size_t i = 0; i < n; ++i) {
                out += i ? "," : "";
                space(out);
                putValue(out, depth + 1);
                space(out);
            }
            out += ']';
        }
        }
    }

    void putObject(std::string& out, int depth)
    {
        out += '{';
        // Unique keys after decoding: Qt keeps the last of duplicates where core/json refuses them.
        std::set<std::string> keys;
        const std::size_t n = below(7);
        bool first = true;
        for (std::size_t i = 0; i < n; ++i) {
            const std::string key = string(3);
            const std::optional<json::Value> decoded = json::tryParse(key);
            if (!decoded || !keys.insert(decoded->asString()).second ||
                (key.find('\\') != std::string::npos && aboveUE000(decoded->asString()))) {
                // Qt sorted two keys written with escapes by UTF-16 code units, which puts a
                // character above U+FFFF before U+E000..U+FFFF, where core/json keeps code point
                // order (json::sortKeys): such keys are left out.
                continue;
            }
            out += first ? "" : ",";
            first = false;
            space(out);
            out += key;
            space(out);
            out += ':';
            space(out);
            putValue(out, depth);
            space(out);
        }
        out += '}';
    }

    static bool aboveUE000(const std::string& text)
    {
        for (const char c : text) {
            if (static_cast<unsigned char>(c) >= 0xEE) {
                return true;
            }
        }
        return false;
    }

    std::mt19937_64 rng_;
    bool negativeZero_;
};

std::vector<std::string> shippedJsonTexts()
{
    std::vector<std::string> texts;
    for (const EmbeddedResource& r : protocolResources()) {
        texts.emplace_back(r.text);
    }
    for (const auto& entry : std::filesystem::directory_iterator(
             std::filesystem::path(GENU_SOURCE_DIR) / "resources" / "robots")) {
        if (entry.path().extension() == ".json") {
            texts.push_back(test::readTextFile(entry.path().string()));
        }
    }
    return texts;
}

TEST(CanonicalJson, ShippedTemplatesKeepTheParametersTextQtWrote)
{
    ASSERT_GE(protocolResources().size(), 8u);
    for (const EmbeddedResource& r : protocolResources()) {
        const std::string expected = qtTemplateParameters(r.text);
        ASSERT_GT(expected.size(), 2u) << r.name;
        const ProtocolVersion t = parseProtocolTemplate(std::string(r.text));
        EXPECT_EQ(t.parameters, expected) << r.name;
        // What an older Genu stored reads back to the same text (addVersion and save canonicalise
        // again).
        EXPECT_EQ(json::canonicalText(json::parse(expected)), expected) << r.name;
    }
}

TEST(CanonicalJson, RandomDocumentsGetTheTextQtWrote)
{
    RandomDocument random(20260101);
    for (int i = 0; i < 20000; ++i) {
        const std::string text = random.object();
        const QJsonDocument qt = qtParse(text);
        ASSERT_TRUE(qt.isObject()) << text;
        ASSERT_EQ(json::canonicalText(json::parse(text)), qtCompact(qt)) << text;
    }
}

TEST(CanonicalJson, ExportsWriteStoredTextsAsBefore)
{
    std::vector<std::string> texts = shippedJsonTexts();
    for (const char* text :
        {"", "{not json", "5", "\"s\"", "null", "[]", "{}", "[1,{\"b\":2,\"a\":1}]",
            R"({"leg_mass_kg": 3.5, "faults": [], "twin": {"leg_com_m": [0.12, 0, 0.1]}})"}) {
        texts.emplace_back(text);
    }
    // Zeros without a sign: Qt read -0 as the integer 0 and exported it as 0; core/json keeps -0.
    RandomDocument random(7, false);
    for (int i = 0; i < 5000; ++i) {
        texts.push_back(random.object());
    }
    for (const std::string& text : texts) {
        ASSERT_EQ(writeJsonTextOf(text), qtWriteJsonText(text)) << text;
    }
}

TEST(CanonicalJson, JsonNumberReadsOneMember)
{
    EXPECT_EQ(jsonNumber(R"({"leg_mass_kg": 3.5, "x": "y"})", "leg_mass_kg"), 3.5);
    EXPECT_EQ(jsonNumber(R"({"leg_mass_kg": 4})", "leg_mass_kg"), 4.0);
    EXPECT_EQ(jsonNumber(R"({"leg_mass_kg": null})", "leg_mass_kg"), std::nullopt);
    EXPECT_EQ(jsonNumber(R"({"leg_mass_kg": "3.5"})", "leg_mass_kg"), std::nullopt);
    EXPECT_EQ(jsonNumber(R"({"other": 1})", "leg_mass_kg"), std::nullopt);
    EXPECT_EQ(jsonNumber(R"([{"leg_mass_kg": 1}])", "leg_mass_kg"), std::nullopt);
    EXPECT_EQ(jsonNumber(R"({"leg_mass_kg": 1e400})", "leg_mass_kg"), std::nullopt);
    EXPECT_EQ(jsonNumber("{not json", "leg_mass_kg"), std::nullopt);
    EXPECT_EQ(jsonNumber("", "leg_mass_kg"), std::nullopt);
}

std::string messageOf(const ProtocolVersion& p)
{
    try {
        validateProtocol(p);
    } catch (const DatabaseError& e) {
        return e.field() + ": " + e.what();
    }
    return {};
}

TEST(CanonicalJson, MalformedParametersSayWhere)
{
    ProtocolVersion p = parseProtocolTemplate(std::string(protocolResources().front().text));
    EXPECT_EQ(messageOf(p), "");
    p.parameters = "{\n  \"repetitions\": 5,\n  \"hold_s\": x\n}";
    const std::string message = messageOf(p);
    EXPECT_NE(message.find("parameters: "), std::string::npos) << message;
    EXPECT_NE(message.find("is not a JSON object (line 3, column 13: "), std::string::npos)
        << message;
    p.parameters = "[1, 2]";
    EXPECT_NE(messageOf(p).find("is not a JSON object"), std::string::npos);
    p.parameters = "{\"a\": [1, 1e999]}";
    EXPECT_NE(
        messageOf(p).find("(line 1, column 11: the number is out of range)"), std::string::npos)
        << messageOf(p);
}

class CanonicalJsonDatabaseTest : public test::DatabaseTest { };

TEST_P(CanonicalJsonDatabaseTest, StoredTemplatesAreTheTextsQtWrote)
{
    auto db = initialise();
    const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
    for (const EmbeddedResource& r : protocolResources()) {
        const std::string name = parseProtocolTemplate(std::string(r.text)).name;
        EXPECT_EQ(db->protocols().latest(therapist, name).parameters, qtTemplateParameters(r.text))
            << r.name;
    }
    EXPECT_EQ(db->protocols().installTemplates(), 0);
}

TEST_P(CanonicalJsonDatabaseTest, SavedParametersAreTheTextQtWrote)
{
    auto db = initialise();
    const Actor therapist = login(*db, "therapist", test::kTherapistPassword);
    ProtocolVersion p = db->protocols().latest(therapist, "Lachman test");
    p.name = "Canonical Lachman";
    p.parameters =
        R"({ "repetitions": 5, "hold_s": 2.50, "nt": 1e6, "wls": {"S": 400.0, "et": 1e-3},
        "amplitude": {"psi_rad": 0.0872664626, "x_m": 1.0E-2}, "note": "\u00e9\t\u0001" })";
    const std::string expected = qtCompact(qtParse(p.parameters));
    EXPECT_EQ(db->protocols().save(therapist, p).parameters, expected);
    EXPECT_EQ(db->protocols().latest(therapist, p.name).parameters, expected);
}

GENU_DATABASE_TEST_SUITE(CanonicalJsonDatabaseTest);

} // namespace
} // namespace genu::database
