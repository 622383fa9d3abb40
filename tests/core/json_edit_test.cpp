// Building and editing json::Value, and writing it back as text (JsonWriter, the canonical form).

#include "core/json/json_value.hpp"
#include "core/json/json_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using genu::json::Value;

std::string textOf(const Value& v)
{
    genu::json::JsonWriter w;
    w.value(v);
    return w.str();
}

std::vector<std::string> keysOf(const Value& object)
{
    std::vector<std::string> keys;
    for (const Value::Member& m : object.asObject()) {
        keys.push_back(m.first);
    }
    return keys;
}

TEST(JsonEdit, FindsMembersToChange)
{
    Value v = genu::json::parse(R"({"a": {"b": 1}})");
    Value* b = v.find("a")->find("b");
    ASSERT_NE(b, nullptr);
    *b = Value(2);
    EXPECT_EQ(v, genu::json::parse(R"({"a": {"b": 2}})"));
    EXPECT_EQ(v.find("x"), nullptr);
    EXPECT_EQ(b->find("x"), nullptr); // not an object
    v.asObject().emplace_back("c", Value(true));
    EXPECT_TRUE(v.find("c")->asBoolean());
}

TEST(JsonEdit, SetRefusesValuesThatAreNotObjects)
{
    Value array = genu::json::parse("[1]");
    EXPECT_THROW(array.set("k", Value(1)), std::logic_error);
    EXPECT_THROW(array.erase("k"), std::logic_error);
    EXPECT_THROW(Value(1).asObject(), std::logic_error);
    Value number(1);
    EXPECT_THROW(number.asArray(), std::logic_error);
}

TEST(JsonEdit, SetReplacesAMemberWhereItIsOrAppendsOne)
{
    Value v = genu::json::parse(R"({"z": 1, "a": 2})");
    EXPECT_EQ(v.set("z", Value("one")).asString(), "one");
    v.set("m", Value(Value::Object{}));
    v.find("m")->set("inner", Value(0.5));
    EXPECT_EQ(keysOf(v), (std::vector<std::string>{"z", "a", "m"}));
    EXPECT_EQ(v, genu::json::parse(R"({"z": "one", "a": 2, "m": {"inner": 0.5}})"));
}

TEST(JsonEdit, EraseRemovesAMember)
{
    Value v = genu::json::parse(R"({"a": 1, "b": 2, "c": 3})");
    EXPECT_TRUE(v.erase("b"));
    EXPECT_FALSE(v.erase("b"));
    EXPECT_EQ(keysOf(v), (std::vector<std::string>{"a", "c"}));
}

TEST(JsonEdit, TryParseTakesMalformedTextAsNone)
{
    EXPECT_FALSE(genu::json::tryParse("{not json").has_value());
    EXPECT_FALSE(genu::json::tryParse("").has_value());
    EXPECT_FALSE(genu::json::tryParse(R"({"a": 1, "a": 2})").has_value());
    ASSERT_TRUE(genu::json::tryParse("[1]").has_value());
    EXPECT_EQ(genu::json::tryParse("[1]")->asArray().size(), 1u);
    EXPECT_EQ(genu::json::tryParse("42")->asNumber(), 42.0);
}

TEST(JsonEdit, SortKeysSortsEveryObject)
{
    Value v =
        genu::json::parse(R"({"b": [{"y": 1, "x": 2}], "a": {"d": 1, "c": {"f": 1, "e": 2}}})");
    genu::json::sortKeys(v);
    EXPECT_EQ(keysOf(v), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(keysOf(*v.find("a")), (std::vector<std::string>{"c", "d"}));
    EXPECT_EQ(keysOf(*v.find("a")->find("c")), (std::vector<std::string>{"e", "f"}));
    EXPECT_EQ(keysOf(v.find("b")->asArray()[0]), (std::vector<std::string>{"x", "y"}));
}

TEST(JsonEdit, SortKeysUsesCodePointOrder)
{
    Value v = genu::json::parse("{\"\xEF\xBF\xBF\": 1, \"\xF0\x9F\x98\x80\": 2, \"\xC3\xA9\": 3, "
                                "\"a\": 4, \"_\": 5, \"Z\": 6, "
                                "\"ab\": 7, \"\": 8, \"\xEE\x80\x80\": 9, \"\\u0001\": 10}");
    genu::json::sortKeys(v);
    EXPECT_EQ(keysOf(v),
        (std::vector<std::string>{"", "\x01", "Z", "_", "a", "ab", "\xC3\xA9", "\xEE\x80\x80",
            "\xEF\xBF\xBF", "\xF0\x9F\x98\x80"}));
}

TEST(JsonEdit, WriterWritesValuesInTheirOrder)
{
    const Value v = genu::json::parse(
        R"({"z": 1, "a": [true, null, "s\n", {}], "x": 0.5, "big": 1e6, "neg": -0.0})");
    EXPECT_EQ(textOf(v), R"({"z":1,"a":[true,null,"s\n",{}],"x":0.5,"big":1e+06,"neg":-0})");
    genu::json::JsonWriter w;
    w.beginArray().value(v.find("a")->asArray()[3]).value(Value("t")).endArray();
    EXPECT_EQ(w.str(), R"([{},"t"])");
    EXPECT_EQ(genu::json::parse(textOf(v)), v);
}

TEST(JsonEdit, WriterWritesNonFiniteNumbersAsNull)
{
    EXPECT_EQ(textOf(genu::json::parse("[1e400, -1e400]")), "[null,null]");
}

struct CanonicalCase {
    const char* text;
    const char* canonical;
};

// Expected texts: what QJsonDocument::fromJson(text).toJson(QJsonDocument::Compact) gives (Qt 6.4);
// tests/database/canonical_json_test.cpp compares against Qt itself.
const CanonicalCase kCanonical[] = {
    {"[5.0, 0.005, 1e-05, 0.00012, 0.0001, 1.0e-7, 12e-7, 0.000001]",
        "[5,0.005,1e-05,0.00012,1e-04,1e-07,1.2e-06,1e-06]"},
    {"[100000.0, 1e5, 1000000.0, 1.25e15, 1e16, 1e17, 9.2e18]",
        "[100000,100000,1000000,1250000000000000,10000000000000000,100000000000000000,"
        "9200000000000000000]"},
    {"[1e20, 1.5e20, 9.3e18, 1e300, 123456789012345678901234, 12345678901234567890]",
        "[1e+20,1.5e+20,9.3e+18,1e+300,1.2345678901234569e+23,12345678901234567000]"},
    {"[-0, -0.0, -9223372036854775808, 9.223372036854775807e18, -2.5e-7]",
        "[0,0,-9223372036854775808,9223372036854776000,-2.5e-07]"},
    {"[0.1, 0.30000000000000004, 123456.7, 0.03490658503988659, 4.9e-324, 1.7976931348623157e308]",
        "[0.1,0.30000000000000004,123456.7,0.03490658503988659,5e-324,1.7976931348623157e+308]"},
    {R"(["\b\f\n\r\t\u0001\u001a\u001f\u007f/\"\\", "\u00e9\u2028\ud83d\ude00"])",
        "[\"\\b\\f\\n\\r\\t\\u0001\\u001a\\u001f\x7F/"
        "\\\"\\\\\",\"\xC3\xA9\xE2\x80\xA8\xF0\x9F\x98\x80\"]"},
    {R"( {"b": 1, "a": {"d": [true, false, null], "c": 2}, "\u00e9": 1, "Z": 1, "_": 1} )",
        R"({"Z":1,"_":1,"a":{"c":2,"d":[true,false,null]},"b":1,"é":1})"},
    {"{}", "{}"},
    {"[]", "[]"},
};

TEST(JsonEdit, CanonicalTextIsQtsCompactForm)
{
    for (const CanonicalCase& c : kCanonical) {
        EXPECT_EQ(genu::json::canonicalText(genu::json::parse(c.text)), c.canonical) << c.text;
    }
}

TEST(JsonEdit, CanonicalTextReadsBackAndIsStable)
{
    for (const CanonicalCase& c : kCanonical) {
        const Value v = genu::json::parse(c.text);
        const std::string once = genu::json::canonicalText(v);
        EXPECT_EQ(genu::json::canonicalText(genu::json::parse(once)), once) << c.text;
    }
}

TEST(JsonEdit, CanonicalTextOfValuesBuiltInCode)
{
    Value v(Value::Object{});
    v.set("n", Value(std::numeric_limits<double>::quiet_NaN()));
    v.set("inf", Value(HUGE_VAL));
    v.set("count", Value(4));
    v.set("x", Value(0.08));
    EXPECT_EQ(genu::json::canonicalText(v), R"({"count":4,"inf":null,"n":null,"x":0.08})");
    EXPECT_EQ(genu::json::canonicalText(Value(1e100)), "1e+100");
    EXPECT_EQ(genu::json::canonicalText(Value(-1e-100)), "-1e-100");
    EXPECT_EQ(genu::json::canonicalText(Value(-123.25)), "-123.25");
    EXPECT_EQ(genu::json::canonicalText(Value("s")), "\"s\"");
}

} // namespace
