#include "core/json/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace genu::json {

std::string quote(std::string_view text)
{
    std::string out;
    out.reserve(text.size() + 2);
    out += '"';
    for (const char c : text) {
        switch (c) {
        case '"':
            out += "\\\"";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '\n':
            out += "\\n";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\t':
            out += "\\t";
            break;
        default:
            if (static_cast<unsigned char>(c) < 0x20) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "\\u%04x",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
                out += buf;
            } else {
                out += c;
            }
        }
    }
    out += '"';
    return out;
}

void JsonWriter::separator()
{
    if (needComma_) {
        out_ += ',';
    }
    needComma_ = true;
}

JsonWriter& JsonWriter::beginObject()
{
    separator();
    out_ += '{';
    needComma_ = false;
    ++depth_;
    return *this;
}

JsonWriter& JsonWriter::endObject()
{
    out_ += '}';
    needComma_ = true;
    --depth_;
    return *this;
}

JsonWriter& JsonWriter::beginArray()
{
    separator();
    out_ += '[';
    needComma_ = false;
    ++depth_;
    return *this;
}

JsonWriter& JsonWriter::endArray()
{
    out_ += ']';
    needComma_ = true;
    --depth_;
    return *this;
}

JsonWriter& JsonWriter::key(std::string_view name)
{
    separator();
    out_ += quote(name);
    out_ += ':';
    needComma_ = false;
    return *this;
}

JsonWriter& JsonWriter::value(double v)
{
    if (!std::isfinite(v)) {
        return null();
    }
    separator();
    // std::to_chars ignores the process locale (Qt sets it; "%g" would write 0,4 under de_DE) and
    // gives the shortest text that reads back to the same double.
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    out_.append(buf, end);
    return *this;
}

JsonWriter& JsonWriter::value(long long v)
{
    separator();
    out_ += std::to_string(v);
    return *this;
}

JsonWriter& JsonWriter::value(bool v)
{
    separator();
    out_ += v ? "true" : "false";
    return *this;
}

JsonWriter& JsonWriter::value(std::string_view v)
{
    separator();
    out_ += quote(v);
    return *this;
}

JsonWriter& JsonWriter::null()
{
    separator();
    out_ += "null";
    return *this;
}

JsonWriter& JsonWriter::value(const Eigen::Ref<const Eigen::MatrixXd>& m)
{
    beginArray();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        beginArray();
        for (Eigen::Index c = 0; c < m.cols(); ++c) {
            value(m(r, c));
        }
        endArray();
    }
    return endArray();
}

JsonWriter& JsonWriter::vector(const Eigen::Ref<const Eigen::VectorXd>& v)
{
    beginArray();
    for (Eigen::Index i = 0; i < v.size(); ++i) {
        value(v[i]);
    }
    return endArray();
}

} // namespace genu::json
