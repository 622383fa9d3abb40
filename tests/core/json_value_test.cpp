#include "core/json/json_value.hpp"

#include "core/json/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using genu::json::ParseError;
using genu::json::Type;
using genu::json::Value;

// The ParseError of text; fails the test when text parses.
ParseError parseErrorOf(const std::string& text)
{
    try {
        genu::json::parse(text);
    } catch (const ParseError& e) {
        return e;
    }
    ADD_FAILURE() << "parsed without error: " << text;
    return ParseError(0, 0, "", "");
}

TEST(JsonValue, ParsesEveryKindOfValue)
{
    const Value v = genu::json::parse(
        R"( {"a": [1, -2.5e3, 0, -0, 0.125E+2], "b": true, "c": false, "d": null, "e": "x", "f": {}} )");
    ASSERT_TRUE(v.isObject());
    ASSERT_EQ(v.asObject().size(), 6u);
    EXPECT_EQ(v.asObject()[0].first, "a");
    const Value::Array& a = v.find("a")->asArray();
    ASSERT_EQ(a.size(), 5u);
    EXPECT_EQ(a[0].asNumber(), 1.0);
    EXPECT_EQ(a[1].asNumber(), -2500.0);
    EXPECT_EQ(a[2].asNumber(), 0.0);
    EXPECT_TRUE(std::signbit(a[3].asNumber()));
    EXPECT_EQ(a[4].asNumber(), 12.5);
    EXPECT_TRUE(v.find("b")->asBoolean());
    EXPECT_FALSE(v.find("c")->asBoolean());
    EXPECT_TRUE(v.find("d")->isNull());
    EXPECT_EQ(v.find("e")->asString(), "x");
    EXPECT_TRUE(v.find("f")->isObject());
    EXPECT_EQ(v.find("g"), nullptr);
}

TEST(JsonValue, ParsesScalarDocuments)
{
    EXPECT_EQ(genu::json::parse("42").asNumber(), 42.0);
    EXPECT_EQ(genu::json::parse("\"s\"").asString(), "s");
    EXPECT_TRUE(genu::json::parse(" null\n").isNull());
    EXPECT_EQ(genu::json::parse("[]").asArray().size(), 0u);
}

TEST(JsonValue, KeepsMemberOrder)
{
    const Value v = genu::json::parse(R"({"z": 1, "a": 2, "m": 3})");
    const Value::Object& o = v.asObject();
    ASSERT_EQ(o.size(), 3u);
    EXPECT_EQ(o[0].first, "z");
    EXPECT_EQ(o[1].first, "a");
    EXPECT_EQ(o[2].first, "m");
}

TEST(JsonValue, ReadsNumbersExactly)
{
    EXPECT_EQ(genu::json::parse("0.1").asNumber(), 0.1);
    EXPECT_EQ(genu::json::parse("2.3077e-6").asNumber(), 2.3077e-6);
    EXPECT_EQ(genu::json::parse("1.7976931348623157e308").asNumber(), 1.7976931348623157e308);
    EXPECT_EQ(genu::json::parse("4.9406564584124654e-324").asNumber(), 4.9406564584124654e-324);
}

TEST(JsonValue, ReadsOutOfRangeNumbersAsInfinityOrZero)
{
    EXPECT_EQ(genu::json::parse("1e999").asNumber(), HUGE_VAL);
    EXPECT_EQ(genu::json::parse("-12.5e400").asNumber(), -HUGE_VAL);
    EXPECT_EQ(genu::json::parse("1e-999").asNumber(), 0.0);
    EXPECT_EQ(genu::json::parse("0.000001e-400").asNumber(), 0.0);
    EXPECT_EQ(genu::json::parse("1000e-1000").asNumber(), 0.0);
}

TEST(JsonValue, DecodesEscapes)
{
    const Value v = genu::json::parse(R"("q\"b\\s\/\b\f\n\r\t\u0041\u00e9\u20ac")");
    EXPECT_EQ(v.asString(), "q\"b\\s/\b\f\n\r\tA\xC3\xA9\xE2\x82\xAC");
}

TEST(JsonValue, DecodesSurrogatePairs)
{
    // U+1F600 as a surrogate pair, and the same character written directly in UTF-8.
    EXPECT_EQ(genu::json::parse(R"("\ud83d\ude00")").asString(), "\xF0\x9F\x98\x80");
    EXPECT_EQ(genu::json::parse("\"\xF0\x9F\x98\x80\"").asString(), "\xF0\x9F\x98\x80");
    EXPECT_EQ(genu::json::parse(R"("\uDBFF\uDFFF")").asString(), "\xF4\x8F\xBF\xBF");
}

TEST(JsonValue, RejectsUnpairedSurrogates)
{
    EXPECT_NE(parseErrorOf(R"("\ud83d")").problem().find("surrogate"), std::string::npos);
    EXPECT_NE(parseErrorOf(R"("\ud83dx")").problem().find("surrogate"), std::string::npos);
    EXPECT_NE(parseErrorOf(R"("\ud83d\u0041")").problem().find("surrogate"), std::string::npos);
    EXPECT_NE(parseErrorOf(R"("\ude00")").problem().find("surrogate"), std::string::npos);
}

TEST(JsonValue, RejectsInvalidUtf8)
{
    EXPECT_NE(parseErrorOf("\"\xC3\"").problem().find("UTF-8"), std::string::npos); // truncated
    EXPECT_NE(
        parseErrorOf("\"\xC0\xAF\"").problem().find("UTF-8"), std::string::npos); // overlong '/'
    EXPECT_NE(
        parseErrorOf("\"\xED\xA0\x80\"").problem().find("UTF-8"), std::string::npos); // surrogate
    EXPECT_NE(parseErrorOf("\"\xF4\x90\x80\x80\"").problem().find("UTF-8"),
        std::string::npos); // > U+10FFFF
    EXPECT_NE(parseErrorOf("\"\x80\"").problem().find("UTF-8"), std::string::npos);
}

TEST(JsonValue, SkipsByteOrderMark)
{
    EXPECT_EQ(genu::json::parse("\xEF\xBB\xBF[1]").asArray().size(), 1u);
}

TEST(JsonValue, ComparesContentNotPosition)
{
    EXPECT_EQ(genu::json::parse(R"({"a":[1,2,{"b":null}]})"),
        genu::json::parse("{\n  \"a\" : [ 1 , 2 , { \"b\" : null } ]\n}"));
    EXPECT_FALSE(genu::json::parse(R"({"a":1})") == genu::json::parse(R"({"a":2})"));
    EXPECT_FALSE(genu::json::parse("1") == genu::json::parse("\"1\""));
}

TEST(JsonValue, RemembersWhereValuesStart)
{
    const Value v = genu::json::parse("{\n  \"a\": [10,\n    \"\xC3\xA9\xC3\xA9\", 7]\n}");
    const Value::Array& a = v.find("a")->asArray();
    EXPECT_EQ(v.line(), 1);
    EXPECT_EQ(v.column(), 1);
    EXPECT_EQ(a[0].line(), 2);
    EXPECT_EQ(a[0].column(), 9);
    EXPECT_EQ(a[1].line(), 3);
    EXPECT_EQ(a[1].column(), 5);
    // Columns count characters: the two-byte characters count once each.
    EXPECT_EQ(a[2].line(), 3);
    EXPECT_EQ(a[2].column(), 11);
}

TEST(JsonValue, ReadsWhatJsonWriterWrites)
{
    genu::json::JsonWriter w;
    w.beginObject()
        .key("text")
        .value("tab\t \"quoted\" \x01 \xE2\x82\xAC")
        .key("x")
        .value(0.1)
        .key("n")
        .value(-7);
    w.key("v").beginArray().value(true).null().endArray().endObject();
    const Value v = genu::json::parse(w.str());
    EXPECT_EQ(v.find("text")->asString(), "tab\t \"quoted\" \x01 \xE2\x82\xAC");
    EXPECT_EQ(v.find("x")->asNumber(), 0.1);
    EXPECT_EQ(v.find("n")->asNumber(), -7.0);
    EXPECT_TRUE(v.find("v")->asArray()[1].isNull());
}

TEST(JsonValue, BuildsValuesInCode)
{
    const Value object(Value::Object{{"name", Value("CF1")}, {"n", Value(3)}, {"x", Value(0.5)},
        {"ok", Value(true)}, {"list", Value(Value::Array{Value(), Value(std::string("s"))})}});
    EXPECT_EQ(object,
        genu::json::parse(R"({"name": "CF1", "n": 3, "x": 0.5, "ok": true, "list": [null, "s"]})"));
    EXPECT_TRUE(Value("text").isString());
    EXPECT_EQ(object.line(), 0);
}

TEST(JsonValue, AccessorThrowsWhenTypeDiffers)
{
    const Value v = genu::json::parse("[1]");
    EXPECT_THROW(v.asObject(), std::logic_error);
    EXPECT_THROW(v.asArray()[0].asString(), std::logic_error);
    EXPECT_EQ(v.find("x"), nullptr);
    EXPECT_EQ(genu::json::typeName(v.type()), "array");
}

struct InvalidDocument {
    const char* text;
    int line;
    int column;
    const char* problemContains;
    const char* path;
};

class JsonValueInvalid : public ::testing::TestWithParam<InvalidDocument> { };

TEST_P(JsonValueInvalid, ReportsLineColumnAndProblem)
{
    const InvalidDocument& d = GetParam();
    const ParseError e = parseErrorOf(d.text);
    EXPECT_EQ(e.line(), d.line) << d.text << ": " << e.what();
    EXPECT_EQ(e.column(), d.column) << d.text << ": " << e.what();
    EXPECT_NE(e.problem().find(d.problemContains), std::string::npos) << d.text << ": " << e.what();
    EXPECT_EQ(e.path(), d.path) << d.text << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(
                  "line " + std::to_string(d.line) + ", column " + std::to_string(d.column)),
        std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Documents, JsonValueInvalid,
    ::testing::Values(InvalidDocument{"", 1, 1, "end of the document", ""},
        InvalidDocument{"   \n  ", 2, 3, "end of the document", ""},
        InvalidDocument{"[1, 2,]", 1, 7, "trailing comma", ""},
        InvalidDocument{"{\"a\": 1,\n }", 2, 2, "trailing comma", ""},
        InvalidDocument{"{\"a\": 1, \"a\": 2}", 1, 10, "duplicate key \"a\"", ""},
        InvalidDocument{"{\"x\": {\"k\": 1,\n  \"k\": 2}}", 2, 3, "duplicate key \"k\"", "/x"},
        InvalidDocument{"{\"m\": NaN}", 1, 7, "invalid literal 'NaN'", "/m"},
        InvalidDocument{"[Infinity]", 1, 2, "invalid literal 'Infinity'", "/0"},
        InvalidDocument{"[-Infinity]", 1, 3, "digit", "/0"},
        InvalidDocument{"[1] x", 1, 5, "after the end of the document", ""},
        InvalidDocument{"{} {}", 1, 4, "after the end of the document", ""},
        InvalidDocument{"[01]", 1, 3, "leading zeros", "/0"},
        InvalidDocument{"[1.]", 1, 4, "decimal point", "/0"},
        InvalidDocument{"[.5]", 1, 2, "invalid literal '.5'", "/0"},
        InvalidDocument{"[+1]", 1, 2, "invalid literal '+1'", "/0"},
        InvalidDocument{"[1e]", 1, 4, "exponent", "/0"},
        InvalidDocument{"[tru]", 1, 2, "invalid literal 'tru'", "/0"},
        InvalidDocument{"{\"a\" 1}", 1, 6, "expected ':'", ""},
        InvalidDocument{"{a: 1}", 1, 2, "expected a key", ""},
        InvalidDocument{"{'a': 1}", 1, 2, "expected a key", ""},
        InvalidDocument{"[1 2]", 1, 4, "expected ',' or ']'", ""},
        InvalidDocument{"{\"a\": 1 \"b\": 2}", 1, 9, "expected ',' or '}'", ""},
        InvalidDocument{"[1, 2", 1, 6, "end of the document", ""},
        InvalidDocument{"\"abc", 1, 5, "missing closing", ""},
        InvalidDocument{"\"a\tb\"", 1, 3, "control character", ""},
        InvalidDocument{"[\"\\x\"]", 1, 3, "invalid escape \\x", "/0"},
        InvalidDocument{"[\"\\u12g4\"]", 1, 7, "hexadecimal digit", "/0"},
        InvalidDocument{"// c\n1", 1, 1, "expected a value", ""},
        InvalidDocument{
            "{\"a\": [0, {\"b\": [true, nul]}]}", 1, 24, "invalid literal 'nul'", "/a/1/b/1"},
        InvalidDocument{"{\"a/b~\": x}", 1, 10, "invalid literal 'x'", "/a~1b~0"}));

TEST(JsonValue, RejectsExcessiveNesting)
{
    const std::string deep = std::string(300, '[') + std::string(300, ']');
    EXPECT_NE(parseErrorOf(deep).problem().find("nesting"), std::string::npos);
    const std::string fine = std::string(200, '[') + std::string(200, ']');
    EXPECT_TRUE(genu::json::parse(fine).isArray());
}

TEST(JsonValue, RejectsDuplicateKeysInLargeObjects)
{
    std::string text = "{";
    for (int i = 0; i < 40; ++i) {
        text += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ", ";
    }
    EXPECT_EQ(genu::json::parse(text + "\"last\": 0}").asObject().size(), 41u);
    const ParseError e = parseErrorOf(text + "\"k3\": 0}");
    EXPECT_NE(e.problem().find("duplicate key \"k3\""), std::string::npos) << e.what();
}

TEST(JsonValue, DuplicateKeysDifferingByEscapeAreDuplicates)
{
    EXPECT_NE(
        parseErrorOf(R"({"A": 1, "\u0041": 2})").problem().find("duplicate"), std::string::npos);
}

TEST(JsonValue, EscapesPointerTokens)
{
    EXPECT_EQ(genu::json::escapePointerToken("a/b~c"), "a~1b~0c");
    EXPECT_EQ(genu::json::escapePointerToken("plain"), "plain");
}

} // namespace
