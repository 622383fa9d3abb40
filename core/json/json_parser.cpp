// json::parse() (core/json/json_value.hpp): a strict RFC 8259 reader that keeps every value's
// line and column and names the JSON pointer of what it refuses.
#include "core/json/json_value.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <limits>
#include <unordered_set>

namespace genu::json {

namespace {

constexpr int kMaxDepth = 256;
// Objects up to this size are checked for duplicate keys by a linear scan; larger ones by a hash
// set.
constexpr std::size_t kLinearDuplicateScan = 16;

void appendUtf8(std::string& out, std::uint32_t cp)
{
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

std::string describeChar(char c)
{
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7F) {
        static constexpr char kHex[] = "0123456789abcdef";
        return std::string("byte 0x") + kHex[u >> 4] + kHex[u & 0xF];
    }
    return std::string("'") + c + "'";
}

class Parser {
public:
    explicit Parser(std::string_view text) : text_(text)
    {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") {
            pos_ = 3;
        }
    }

    Value document()
    {
        skipWhitespace();
        Value v = value(0);
        skipWhitespace();
        if (pos_ < text_.size()) {
            fail("unexpected " + describeChar(text_[pos_]) + " after the end of the document");
        }
        return v;
    }

private:
    // A step of the JSON pointer of the value being read: an object key or an array index.
    struct Segment {
        const std::string* key = nullptr;
        std::size_t index = 0;
    };

    [[noreturn]] void fail(const std::string& problem) const { failAt(line_, column_, problem); }

    [[noreturn]] void failAt(int line, int column, const std::string& problem) const
    {
        std::string path;
        for (const Segment& s : path_) {
            path += '/';
            path += s.key != nullptr ? escapePointerToken(*s.key) : std::to_string(s.index);
        }
        throw ParseError(line, column, std::move(path), problem);
    }

    bool atEnd() const noexcept { return pos_ >= text_.size(); }
    char peek() const noexcept { return text_[pos_]; }

    // Advances over one byte; columns count characters, so UTF-8 continuation bytes do not count.
    void advance() noexcept
    {
        const char c = text_[pos_++];
        if (c == '\n') {
            ++line_;
            column_ = 1;
        } else if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
            ++column_;
        }
    }

    void skipWhitespace() noexcept
    {
        while (!atEnd()) {
            const char c = peek();
            if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
                return;
            }
            advance();
        }
    }

    void expect(char c, const char* what)
    {
        if (atEnd()) {
            fail(std::string("unexpected end of the document: expected ") + what);
        }
        if (peek() != c) {
            fail("expected " + std::string(what) + ", found " + describeChar(peek()));
        }
        advance();
    }

    Value value(int depth)
    {
        if (atEnd()) {
            fail("unexpected end of the document: expected a value");
        }
        const int line = line_;
        const int column = column_;
        Value v;
        const char c = peek();
        if (c == '{') {
            v = object(depth + 1);
        } else if (c == '[') {
            v = array(depth + 1);
        } else if (c == '"') {
            v = Value(string());
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            v = number();
        } else {
            v = literal();
        }
        v.setPosition(line, column);
        return v;
    }

    void checkDepth(int depth) const
    {
        if (depth > kMaxDepth) {
            fail("nesting deeper than " + std::to_string(kMaxDepth) + " levels");
        }
    }

    Value object(int depth)
    {
        checkDepth(depth);
        advance(); // '{'
        Value::Object members;
        std::unordered_set<std::string> seen;
        skipWhitespace();
        if (!atEnd() && peek() == '}') {
            advance();
            return Value(std::move(members));
        }
        while (true) {
            skipWhitespace();
            if (atEnd()) {
                fail("unexpected end of the document: expected a key");
            }
            if (peek() != '"') {
                fail(peek() == '}' ? "trailing comma before '}'"
                                   : "expected a key (a string), found " + describeChar(peek()));
            }
            const int keyLine = line_;
            const int keyColumn = column_;
            std::string key = string();
            if (isDuplicate(members, seen, key)) {
                failAt(keyLine, keyColumn, "duplicate key \"" + key + "\"");
            }
            skipWhitespace();
            expect(':', "':' after the key");
            skipWhitespace();
            path_.push_back({&key, 0});
            Value v = value(depth);
            path_.pop_back();
            members.emplace_back(std::move(key), std::move(v));
            skipWhitespace();
            if (atEnd()) {
                fail("unexpected end of the document: expected ',' or '}'");
            }
            if (peek() == '}') {
                advance();
                return Value(std::move(members));
            }
            expect(',', "',' or '}' after an object member");
        }
    }

    static bool isDuplicate(
        const Value::Object& members, std::unordered_set<std::string>& seen, const std::string& key)
    {
        if (members.size() < kLinearDuplicateScan) {
            for (const Value::Member& m : members) {
                if (m.first == key) {
                    return true;
                }
            }
            return false;
        }
        if (seen.empty()) {
            for (const Value::Member& m : members) {
                seen.insert(m.first);
            }
        }
        return !seen.insert(key).second;
    }

    Value array(int depth)
    {
        checkDepth(depth);
        advance(); // '['
        Value::Array elements;
        skipWhitespace();
        if (!atEnd() && peek() == ']') {
            advance();
            return Value(std::move(elements));
        }
        while (true) {
            skipWhitespace();
            if (!atEnd() && peek() == ']') {
                fail("trailing comma before ']'");
            }
            path_.push_back({nullptr, elements.size()});
            elements.push_back(value(depth));
            path_.pop_back();
            skipWhitespace();
            if (atEnd()) {
                fail("unexpected end of the document: expected ',' or ']'");
            }
            if (peek() == ']') {
                advance();
                return Value(std::move(elements));
            }
            expect(',', "',' or ']' after an array element");
        }
    }

    Value literal()
    {
        std::size_t end = pos_;
        while (end < text_.size()) {
            const char c = text_[end];
            const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '+' || c == '-';
            if (!word) {
                break;
            }
            ++end;
        }
        const std::string_view word = text_.substr(pos_, end - pos_);
        if (word.empty()) {
            fail("expected a value, found " + describeChar(peek()));
        }
        Value v;
        if (word == "true") {
            v = Value(true);
        } else if (word == "false") {
            v = Value(false);
        } else if (word != "null") {
            fail("invalid literal '" + std::string(word) +
                "' (JSON has true, false, null and finite numbers)");
        }
        while (pos_ < end) {
            advance();
        }
        return v;
    }

    static bool isDigit(char c) noexcept { return c >= '0' && c <= '9'; }

    Value number()
    {
        const std::size_t start = pos_;
        if (peek() == '-') {
            advance();
        }
        if (atEnd() || !isDigit(peek())) {
            fail("expected a digit in a number");
        }
        if (peek() == '0') {
            advance();
            if (!atEnd() && isDigit(peek())) {
                fail("leading zeros are not allowed in a number");
            }
        } else {
            while (!atEnd() && isDigit(peek())) {
                advance();
            }
        }
        if (!atEnd() && peek() == '.') {
            advance();
            if (atEnd() || !isDigit(peek())) {
                fail("expected a digit after the decimal point");
            }
            while (!atEnd() && isDigit(peek())) {
                advance();
            }
        }
        if (!atEnd() && (peek() == 'e' || peek() == 'E')) {
            advance();
            if (!atEnd() && (peek() == '+' || peek() == '-')) {
                advance();
            }
            if (atEnd() || !isDigit(peek())) {
                fail("expected a digit in the exponent");
            }
            while (!atEnd() && isDigit(peek())) {
                advance();
            }
        }
        return Value(numberFromText(text_.substr(start, pos_ - start)));
    }

    // The grammar is already checked; from_chars is locale-independent. Out of range: overflow
    // gives
    // +-infinity and underflow +-0, told apart by the decimal exponent of the first significant
    // digit.
    static double numberFromText(std::string_view s)
    {
        double result = 0.0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), result);
        if (ec == std::errc()) {
            return result;
        }
        const bool negative = s.front() == '-';
        long exponent = 0;
        const std::size_t e = s.find_first_of("eE");
        if (e != std::string_view::npos) {
            std::string_view digits = s.substr(e + 1);
            const bool negativeExponent = !digits.empty() && digits.front() == '-';
            if (!digits.empty() && (digits.front() == '-' || digits.front() == '+')) {
                digits.remove_prefix(1);
            }
            for (const char c : digits) {
                exponent = std::min(exponent * 10 + (c - '0'), 100000L);
            }
            if (negativeExponent) {
                exponent = -exponent;
            }
        }
        const std::string_view mantissa = s.substr(
            negative ? 1 : 0, (e == std::string_view::npos ? s.size() : e) - (negative ? 1 : 0));
        const std::size_t point = mantissa.find('.');
        const std::size_t integerDigits = point == std::string_view::npos ? mantissa.size() : point;
        const std::size_t first = mantissa.find_first_not_of("0.");
        long position =
            0; // decimal exponent of the first significant digit, before the exponent part
        if (first != std::string_view::npos) {
            position = first < integerDigits ? static_cast<long>(integerDigits - first) - 1
                                             : -static_cast<long>(first - integerDigits);
        }
        const double magnitude =
            exponent + position > 0 ? std::numeric_limits<double>::infinity() : 0.0;
        return negative ? -magnitude : magnitude;
    }

    static int hexDigit(char c) noexcept
    {
        if (c >= '0' && c <= '9') {
            return c - '0';
        }
        if (c >= 'a' && c <= 'f') {
            return c - 'a' + 10;
        }
        if (c >= 'A' && c <= 'F') {
            return c - 'A' + 10;
        }
        return -1;
    }

    std::uint32_t hex4()
    {
        std::uint32_t cp = 0;
        for (int i = 0; i < 4; ++i) {
            if (atEnd()) {
                fail("unexpected end of the document in a \\u escape");
            }
            const int d = hexDigit(peek());
            if (d < 0) {
                fail("expected a hexadecimal digit in a \\u escape, found " + describeChar(peek()));
            }
            cp = cp * 16 + static_cast<std::uint32_t>(d);
            advance();
        }
        return cp;
    }

    void escape(std::string& out)
    {
        const int line = line_;
        const int column = column_;
        advance(); // '\'
        if (atEnd()) {
            fail("unexpected end of the document in a string");
        }
        const char c = peek();
        advance();
        switch (c) {
        case '"':
            out += '"';
            return;
        case '\\':
            out += '\\';
            return;
        case '/':
            out += '/';
            return;
        case 'b':
            out += '\b';
            return;
        case 'f':
            out += '\f';
            return;
        case 'n':
            out += '\n';
            return;
        case 'r':
            out += '\r';
            return;
        case 't':
            out += '\t';
            return;
        case 'u':
            break;
        default:
            failAt(line, column, "invalid escape \\" + std::string(1, c));
        }
        std::uint32_t cp = hex4();
        if (cp >= 0xDC00 && cp <= 0xDFFF) {
            failAt(line, column, "unpaired low surrogate in a \\u escape");
        }
        if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (text_.substr(pos_, 2) != "\\u") {
                failAt(line, column, "high surrogate in a \\u escape without its low surrogate");
            }
            advance();
            advance();
            const std::uint32_t low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) {
                failAt(line, column, "high surrogate in a \\u escape without its low surrogate");
            }
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
        }
        appendUtf8(out, cp);
    }

    // Copies one UTF-8 encoded character, rejecting overlong forms, surrogates and values above
    // U+10FFFF.
    void utf8Character(std::string& out)
    {
        const auto lead = static_cast<unsigned char>(peek());
        int length = 0;
        std::uint32_t cp = 0;
        if (lead >= 0xC2 && lead <= 0xDF) {
            length = 2;
            cp = lead & 0x1Fu;
        } else if (lead >= 0xE0 && lead <= 0xEF) {
            length = 3;
            cp = lead & 0x0Fu;
        } else if (lead >= 0xF0 && lead <= 0xF4) {
            length = 4;
            cp = lead & 0x07u;
        } else {
            fail("invalid UTF-8 (" + describeChar(peek()) + ")");
        }
        if (text_.size() - pos_ < static_cast<std::size_t>(length)) {
            fail("invalid UTF-8 (truncated character)");
        }
        for (int i = 1; i < length; ++i) {
            const auto b = static_cast<unsigned char>(text_[pos_ + static_cast<std::size_t>(i)]);
            if ((b & 0xC0) != 0x80) {
                fail("invalid UTF-8 (" + describeChar(static_cast<char>(b)) +
                    " is not a continuation byte)");
            }
            cp = (cp << 6) | (b & 0x3Fu);
        }
        const std::uint32_t minimum = length == 2 ? 0x80 : length == 3 ? 0x800 : 0x10000;
        if (cp < minimum || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
            fail("invalid UTF-8 (overlong form, surrogate or value above U+10FFFF)");
        }
        for (int i = 0; i < length; ++i) {
            out += peek();
            advance();
        }
    }

    std::string string()
    {
        advance(); // '"'
        std::string out;
        while (true) {
            if (atEnd()) {
                fail("unexpected end of the document in a string (missing closing '\"')");
            }
            const char c = peek();
            const auto u = static_cast<unsigned char>(c);
            if (c == '"') {
                advance();
                return out;
            }
            if (c == '\\') {
                escape(out);
            } else if (u < 0x20) {
                fail("unescaped control character (" + describeChar(c) + ") in a string");
            } else if (u < 0x80) {
                out += c;
                advance();
            } else {
                utf8Character(out);
            }
        }
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
    std::vector<Segment> path_;
};

} // namespace

Value parse(std::string_view text) { return Parser(text).document(); }

} // namespace genu::json
