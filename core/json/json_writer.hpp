#pragma once

#include "core/json/json_value.hpp"

#include <Eigen/Core>

#include <string>
#include <string_view>

namespace genu::json {

// Builds one JSON document as text, with doubles in the shortest form that reads back exactly and
// non-finite numbers written as null (JSON has no NaN). Usage:
//   JsonWriter w; w.beginObject(); w.key("rank"); w.value(15); w.endObject(); w.str();
class JsonWriter {
public:
    JsonWriter& beginObject();
    JsonWriter& endObject();
    JsonWriter& beginArray();
    JsonWriter& endArray();
    JsonWriter& key(std::string_view name);
    JsonWriter& value(double v);
    JsonWriter& value(long long v);
    JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
    JsonWriter& value(std::size_t v) { return value(static_cast<long long>(v)); }
    JsonWriter& value(bool v);
    JsonWriter& value(std::string_view v);
    JsonWriter& value(const char* v) { return value(std::string_view(v)); }
    JsonWriter& null();
    // A vector as an array, a matrix as an array of rows.
    JsonWriter& value(const Eigen::Ref<const Eigen::MatrixXd>& m);
    JsonWriter& vector(const Eigen::Ref<const Eigen::VectorXd>& v);
    // A parsed or built value, members in their order, numbers as value(double) writes them.
    JsonWriter& value(const Value& v);

    const std::string& str() const noexcept { return out_; }

private:
    void separator();

    std::string out_;
    bool needComma_ = false;
    int depth_ = 0;
};

// Quotes and escapes text as a JSON string (control characters as \u00XX).
std::string quote(std::string_view text);

// The canonical compact text of VALUE, in which Genu stores protocol parameters and compares them
// (an unchanged template compares equal to the stored one); byte for byte the compact form of Qt's
// JSON documents, which wrote them before this library. No whitespace; the members of every object
// sorted as sortKeys() sorts them; a whole number in [-2^63, 2^63) as an integer (100000, and 0 for
// -0), any other number in the shortest form that reads back exactly, with an exponent only when
// that is shorter (0.005, 0.0123, 1e-05, 1.5e+20); non-finite numbers as null; in strings, the
// escapes \" \\ \b \f \n \r \t and \u00xx for the other control characters, everything else as it
// is (UTF-8).
std::string canonicalText(const Value& value);

} // namespace genu::json
