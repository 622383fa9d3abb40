#pragma once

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

    const std::string& str() const noexcept { return out_; }

private:
    void separator();

    std::string out_;
    bool needComma_ = false;
    int depth_ = 0;
};

// Quotes and escapes text as a JSON string (control characters as \u00XX).
std::string quote(std::string_view text);

} // namespace genu::json
