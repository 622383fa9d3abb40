#include "core/model/robot_description_loader.hpp"

#include "core/json/json_value.hpp"
#include "core/json/json_writer.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/gravity_parameter_names.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>

namespace genu::model {

DescriptionError::DescriptionError(std::string keyPath, std::string problem, int line, int column)
    : std::runtime_error(keyPath.empty() ? problem : keyPath + ": " + problem),
      keyPath_(std::move(keyPath)), problem_(std::move(problem)), line_(line), column_(column)
{
}

namespace {

constexpr std::string_view kFormat = "genu-robot-description";
constexpr int kFormatVersion = 1;
constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
// Inertia checks allow this fraction of the trace: the lab publishes inertia rounded to 1e-5 kg
// m^2, which can push a thin rod's principal moments just across the triangle inequality.
constexpr double kInertiaTolerance = 1e-4;

// Keys of the nine bodies in the paper's order (enum Body).
constexpr std::array<std::string_view, kBodyCount> kBodyKeys{
    "11", "12", "21", "22", "31", "32", "41", "42", "m"};

// Shortest text that reads back to v (locale-independent).
std::string formatNumber(double v)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

std::string keyList(std::initializer_list<std::string_view> keys)
{
    std::string out;
    for (const std::string_view k : keys) {
        out += out.empty() ? "" : ", ";
        out += k;
    }
    return out;
}

// A JSON value together with its key path, with typed, validating accessors.
class Node {
public:
    Node(const json::Value& value, std::string path) : value_(&value), path_(std::move(path)) { }

    const json::Value& value() const noexcept { return *value_; }
    const std::string& path() const noexcept { return path_; }

    [[noreturn]] void fail(const std::string& problem) const
    {
        throw DescriptionError(path_, problem);
    }

    void requireType(json::Type type) const
    {
        if (value_->type() != type) {
            fail("expected " + withArticle(type) + ", found " + withArticle(value_->type()));
        }
    }

    // Checks that this object has exactly the required keys, plus any of the optional ones.
    void requireKeys(std::initializer_list<std::string_view> required,
        std::initializer_list<std::string_view> optional = {}) const
    {
        requireType(json::Type::Object);
        for (const json::Value::Member& m : value_->asObject()) {
            const bool known =
                std::find(required.begin(), required.end(), m.first) != required.end() ||
                std::find(optional.begin(), optional.end(), m.first) != optional.end();
            if (!known) {
                std::string expected = keyList(required);
                if (optional.size() > 0) {
                    expected += " (optional: " + keyList(optional) + ")";
                }
                throw DescriptionError(
                    childPath(m.first), "unknown key (expected one of: " + expected + ")");
            }
        }
        for (const std::string_view k : required) {
            if (value_->find(k) == nullptr) {
                throw DescriptionError(childPath(k), "missing key");
            }
        }
    }

    Node member(std::string_view key) const
    {
        requireType(json::Type::Object);
        const json::Value* v = value_->find(key);
        if (v == nullptr) {
            throw DescriptionError(childPath(key), "missing key");
        }
        return Node(*v, childPath(key));
    }

    std::optional<Node> optionalMember(std::string_view key) const
    {
        requireType(json::Type::Object);
        const json::Value* v = value_->find(key);
        if (v == nullptr) {
            return std::nullopt;
        }
        return Node(*v, childPath(key));
    }

    // The elements of an array; count >= 0 requires exactly that many.
    std::vector<Node> elements(int count = -1) const
    {
        requireType(json::Type::Array);
        const json::Value::Array& a = value_->asArray();
        if (count >= 0 && a.size() != static_cast<std::size_t>(count)) {
            fail("expected " + std::to_string(count) + " elements, found " +
                std::to_string(a.size()));
        }
        std::vector<Node> out;
        out.reserve(a.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            out.emplace_back(a[i], path_ + "/" + std::to_string(i));
        }
        return out;
    }

    double number() const
    {
        requireType(json::Type::Number);
        const double v = value_->asNumber();
        if (!std::isfinite(v)) {
            fail("non-finite number " + formatNumber(v));
        }
        return v;
    }

    double positive() const
    {
        const double v = number();
        if (!(v > 0.0)) {
            fail("must be positive, found " + formatNumber(v));
        }
        return v;
    }

    double nonNegative() const
    {
        const double v = number();
        if (v < 0.0) {
            fail("must not be negative, found " + formatNumber(v));
        }
        return v;
    }

    // A number within (low, high], or (low, high) when the high end is open.
    double inRange(double low, double high, bool highOpen = false) const
    {
        const double v = number();
        if (!(v > low && (highOpen ? v < high : v <= high))) {
            fail("must be in (" + formatNumber(low) + ", " + formatNumber(high) +
                (highOpen ? ")" : "]") + ", found " + formatNumber(v));
        }
        return v;
    }

    int integer(int low, int high) const
    {
        const double v = number();
        if (v != std::floor(v)) {
            fail("expected an integer, found " + formatNumber(v));
        }
        if (v < low || v > high) {
            fail("must be in [" + std::to_string(low) + ", " + std::to_string(high) + "], found " +
                formatNumber(v));
        }
        return static_cast<int>(v);
    }

    std::string string() const
    {
        requireType(json::Type::String);
        return value_->asString();
    }

    std::string nonEmptyString() const
    {
        std::string s = string();
        if (s.empty()) {
            fail("must not be empty");
        }
        return s;
    }

    std::string childPath(std::string_view key) const
    {
        return path_ + "/" + json::escapePointerToken(key);
    }

private:
    static std::string withArticle(json::Type type)
    {
        const std::string_view name = json::typeName(type);
        return (name == "array" || name == "object" ? "an " : "a ") + std::string(name);
    }

    const json::Value* value_;
    std::string path_;
};

template <std::size_t N>
std::array<double, N> numbers(const Node& node, double (Node::*read)() const)
{
    const std::vector<Node> e = node.elements(static_cast<int>(N));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
        out[i] = (e[i].*read)();
    }
    return out;
}

Eigen::Vector4d vector4(const Node& node, double (Node::*read)() const)
{
    const std::array<double, 4> a = numbers<4>(node, read);
    return {a[0], a[1], a[2], a[3]};
}

double radians(const Node& node, double (Node::*read)() const)
{
    return (node.*read)() * kRadiansPerDegree;
}

// Decodes one RFC 6901 reference token; nullopt when it has a '~' not followed by 0 or 1.
std::optional<std::string> unescapeToken(std::string_view token)
{
    std::string out;
    for (std::size_t i = 0; i < token.size(); ++i) {
        if (token[i] != '~') {
            out += token[i];
        } else if (i + 1 < token.size() && (token[i + 1] == '0' || token[i + 1] == '1')) {
            out += token[i + 1] == '0' ? '~' : '/';
            ++i;
        } else {
            return std::nullopt;
        }
    }
    return out;
}

// Whether a JSON pointer names an existing value; a "*" token must hold for every element of a
// non-empty array or every member of a non-empty object.
bool pointerExists(const json::Value& v, std::string_view pointer)
{
    if (pointer.empty()) {
        return true;
    }
    const std::size_t next = pointer.find('/', 1);
    const std::string_view raw =
        pointer.substr(1, next == std::string_view::npos ? std::string_view::npos : next - 1);
    const std::string_view rest =
        next == std::string_view::npos ? std::string_view() : pointer.substr(next);
    if (raw == "*") {
        if (v.isArray()) {
            const json::Value::Array& a = v.asArray();
            return !a.empty() && std::all_of(a.begin(), a.end(), [&](const json::Value& e) {
                return pointerExists(e, rest);
            });
        }
        if (v.isObject()) {
            const json::Value::Object& o = v.asObject();
            return !o.empty() && std::all_of(o.begin(), o.end(), [&](const json::Value::Member& m) {
                return pointerExists(m.second, rest);
            });
        }
        return false;
    }
    const std::optional<std::string> token = unescapeToken(raw);
    if (!token) {
        return false;
    }
    if (v.isObject()) {
        const json::Value* child = v.find(*token);
        return child != nullptr && pointerExists(*child, rest);
    }
    if (v.isArray()) {
        const json::Value::Array& a = v.asArray();
        const bool digits = !token->empty() &&
            std::all_of(token->begin(), token->end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits || (token->size() > 1 && token->front() == '0') || token->size() > 9) {
            return false;
        }
        const std::size_t index = std::stoul(*token);
        return index < a.size() && pointerExists(a[index], rest);
    }
    return false;
}

GeometryParameters readGeometry(const Node& node)
{
    node.requireKeys({"base_radius_m", "central_offset_m", "beta2_deg", "beta3_deg",
        "platform_radius_m", "alpha2_deg", "alpha3_deg"});
    GeometryParameters p;
    p.baseRadius = numbers<3>(node.member("base_radius_m"), &Node::positive);
    p.centralOffset = node.member("central_offset_m").number();
    p.beta2 = radians(node.member("beta2_deg"), &Node::number);
    p.beta3 = radians(node.member("beta3_deg"), &Node::number);
    p.platformRadius = numbers<3>(node.member("platform_radius_m"), &Node::positive);
    p.alpha2 = radians(node.member("alpha2_deg"), &Node::number);
    p.alpha3 = radians(node.member("alpha3_deg"), &Node::number);
    return p;
}

void checkInertia(const Node& node, const Eigen::Matrix3d& inertia)
{
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d moments = solver.eigenvalues(); // ascending
    const double tolerance = kInertiaTolerance * std::max(inertia.trace(), 0.0) + 1e-12;
    const std::string list = formatNumber(moments[0]) + ", " + formatNumber(moments[1]) + ", " +
        formatNumber(moments[2]);
    if (moments[0] < -tolerance) {
        node.fail("inertia not positive semi-definite (principal moments " + list + ")");
    }
    if (moments[0] + moments[1] < moments[2] - tolerance) {
        node.fail("principal moments " + list +
            " violate the triangle inequality (the two smaller must sum to at least the largest)");
    }
}

InertialBody readBody(const Node& node)
{
    node.requireKeys({"mass_kg", "com_m", "inertia_kg_m2"});
    InertialBody b;
    const Node mass = node.member("mass_kg");
    b.mass = mass.number();
    if (b.mass < 0.0) {
        mass.fail("negative mass " + formatNumber(b.mass));
    }
    const std::array<double, 3> c = numbers<3>(node.member("com_m"), &Node::number);
    b.centreOfMass = {c[0], c[1], c[2]};
    const Node inertiaNode = node.member("inertia_kg_m2");
    const std::array<double, 6> i = numbers<6>(inertiaNode, &Node::number);
    b.inertia << i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5];
    checkInertia(inertiaNode, b.inertia);
    return b;
}

Limits readLimits(const Node& node)
{
    node.requireKeys({"strokes_m", "spherical_cone_deg", "central_u_joint_deg", "determinant_min",
        "ots_angle_min_deg", "speed_max_m_s"});
    Limits l;
    const std::vector<Node> strokes = node.member("strokes_m").elements(kActuatorCount);
    for (std::size_t k = 0; k < strokes.size(); ++k) {
        const std::array<double, 2> s = numbers<2>(strokes[k], &Node::positive);
        if (s[0] >= s[1]) {
            strokes[k].fail(
                "inverted stroke: min " + formatNumber(s[0]) + " >= max " + formatNumber(s[1]));
        }
        l.strokes[k] = {s[0], s[1]};
    }
    l.sphericalConeMax = node.member("spherical_cone_deg").inRange(0.0, 180.0) * kRadiansPerDegree;
    l.centralUJointMax = node.member("central_u_joint_deg").inRange(0.0, 180.0) * kRadiansPerDegree;
    l.determinantMin = node.member("determinant_min").positive();
    // The OTS angles are folded into [0, 90] deg, so a threshold of 90 or more flags every pose.
    l.otsAngleMin = node.member("ots_angle_min_deg").inRange(0.0, 90.0, true) * kRadiansPerDegree;
    l.speedMax = numbers<kActuatorCount>(node.member("speed_max_m_s"), &Node::positive);
    return l;
}

Drive readDrive(const Node& node)
{
    node.requireKeys({"force_per_volt_n", "saturation_v", "metres_per_count",
        "reflected_inertia_kg", "current_loop_time_constant_s", "dac_bits"});
    Drive d;
    d.forcePerVolt = node.member("force_per_volt_n").positive();
    d.saturationVolts = node.member("saturation_v").positive();
    d.metresPerCount = node.member("metres_per_count").positive();
    d.reflectedInertia = node.member("reflected_inertia_kg").nonNegative();
    d.currentLoopTimeConstant = node.member("current_loop_time_constant_s").nonNegative();
    d.dacBits = node.member("dac_bits").integer(1, 32);
    return d;
}

Friction readFriction(const Node& node)
{
    node.requireKeys({"coulomb_n", "viscous_n_s_per_m", "smoothing_velocity_m_s"},
        {"coulomb_sd_n", "viscous_sd_n_s_per_m"});
    Friction f;
    f.coulomb = node.member("coulomb_n").nonNegative();
    f.viscous = node.member("viscous_n_s_per_m").nonNegative();
    f.smoothingVelocity = node.member("smoothing_velocity_m_s").positive();
    if (const std::optional<Node> sd = node.optionalMember("coulomb_sd_n")) {
        f.coulombUncertainty = sd->nonNegative();
    }
    if (const std::optional<Node> sd = node.optionalMember("viscous_sd_n_s_per_m")) {
        f.viscousUncertainty = sd->nonNegative();
    }
    return f;
}

Gains readGains(const Node& node)
{
    node.requireKeys({"kp_n_per_m", "kd_n_s_per_m"});
    Gains g;
    g.kp = vector4(node.member("kp_n_per_m"), &Node::nonNegative);
    g.kd = vector4(node.member("kd_n_s_per_m"), &Node::nonNegative);
    return g;
}

int parameterIndex(const Node& node)
{
    const std::string name = node.string();
    const int index = gravityParameterIndex(name);
    if (index < 0) {
        node.fail("unknown gravitational parameter " + quoted(name) +
            " (expected m11, mx11, ..., mz42, m_m, mx_m, my_m, mz_m)");
    }
    return index;
}

RelevantParameter readRelevantParameter(const Node& node)
{
    node.requireKeys({"name", "leading", "terms"}, {"value"});
    RelevantParameter r;
    r.name = node.member("name").nonEmptyString();
    const Node leading = node.member("leading");
    r.leading = parameterIndex(leading);
    const Node terms = node.member("terms");
    const std::vector<Node> elements = terms.elements();
    if (elements.empty()) {
        terms.fail("expected at least one term");
    }
    for (const Node& t : elements) {
        t.requireKeys({"parameter", "coefficient"});
        const Node parameter = t.member("parameter");
        ParameterTerm term{parameterIndex(parameter), t.member("coefficient").number()};
        for (const ParameterTerm& earlier : r.terms) {
            if (earlier.parameter == term.parameter) {
                parameter.fail(
                    "parameter " + quoted(parameter.string()) + " appears twice in the terms");
            }
        }
        r.terms.push_back(term);
    }
    const bool leadingInTerms = std::any_of(r.terms.begin(), r.terms.end(),
        [&](const ParameterTerm& t) { return t.parameter == r.leading; });
    if (!leadingInTerms) {
        leading.fail("leading parameter " + quoted(leading.string()) + " is not one of the terms");
    }
    if (const std::optional<Node> value = node.optionalMember("value")) {
        r.hasIdentifiedValue = true;
        r.identifiedValue = value->number();
    }
    return r;
}

std::vector<ProposedValue> readProposed(const Node& node, const json::Value& document)
{
    node.requireType(json::Type::Object);
    std::vector<ProposedValue> out;
    for (const json::Value::Member& m : node.value().asObject()) {
        const Node entry(m.second, node.childPath(m.first));
        if (m.first.empty() || m.first.front() != '/') {
            entry.fail("a proposed key must be a JSON pointer starting with '/'");
        }
        if (!pointerExists(document, m.first)) {
            entry.fail("proposed key " + quoted(m.first) + " names no value of this description");
        }
        out.push_back({m.first, entry.nonEmptyString()});
    }
    return out;
}

RobotDescription readDescription(const json::Value& document)
{
    const Node root(document, "");
    root.requireType(json::Type::Object);
    // The format is checked before the keys: another format or version may have other keys.
    const Node format = root.member("format");
    if (format.string() != kFormat) {
        format.fail("unsupported format " + quoted(format.string()) + " (expected " +
            quoted(kFormat) + ")");
    }
    const Node version = root.member("format_version");
    if (const double v = version.number(); v != kFormatVersion) {
        version.fail("unsupported format version " + formatNumber(v) +
            " (this build reads version " + std::to_string(kFormatVersion) + ")");
    }
    root.requireKeys(
        {"format", "format_version", "name", "configuration", "source", "geometry", "bodies",
            "limits", "drives", "friction", "gains", "home_pose", "proposed"},
        {"relevant_parameters", "watchdog_timeout_s"});
    RobotDescription d;
    d.name = root.member("name").nonEmptyString();
    d.configuration = root.member("configuration").nonEmptyString();
    d.source = root.member("source").string();
    d.geometryParameters = readGeometry(root.member("geometry"));
    d.geometry = geometryFromParameters(d.geometryParameters);

    const Node bodies = root.member("bodies");
    bodies.requireKeys({kBodyKeys[0], kBodyKeys[1], kBodyKeys[2], kBodyKeys[3], kBodyKeys[4],
        kBodyKeys[5], kBodyKeys[6], kBodyKeys[7], kBodyKeys[8]});
    for (std::size_t b = 0; b < kBodyKeys.size(); ++b) {
        d.bodies[b] = readBody(bodies.member(kBodyKeys[b]));
    }
    d.limits = readLimits(root.member("limits"));
    const std::vector<Node> drives = root.member("drives").elements(kActuatorCount);
    const std::vector<Node> friction = root.member("friction").elements(kActuatorCount);
    for (std::size_t k = 0; k < static_cast<std::size_t>(kActuatorCount); ++k) {
        d.drives[k] = readDrive(drives[k]);
        d.friction[k] = readFriction(friction[k]);
    }
    const Node gains = root.member("gains");
    gains.requireKeys({"paper", "lab"});
    d.paperGains = readGains(gains.member("paper"));
    d.labGains = readGains(gains.member("lab"));
    d.homePose = vector4(root.member("home_pose"), &Node::number);
    // Optional: descriptions recorded before it existed had the twin's fixed timeout of 0.25 s.
    if (const std::optional<Node> watchdog = root.optionalMember("watchdog_timeout_s")) {
        d.watchdogTimeoutSeconds = watchdog->inRange(0.001, 10.0);
    }
    d.proposed = readProposed(root.member("proposed"), document);

    if (const std::optional<Node> relevant = root.optionalMember("relevant_parameters")) {
        for (const Node& r : relevant->elements()) {
            RelevantParameter p = readRelevantParameter(r);
            for (const RelevantParameter& earlier : d.relevantParameters) {
                if (earlier.name == p.name) {
                    r.member("name").fail(
                        "relevant parameter " + quoted(p.name) + " is defined twice");
                }
            }
            d.relevantParameters.push_back(std::move(p));
        }
    }
    return d;
}

// Degrees that convert back to exactly these radians (the file holds degrees, the value radians);
// of the candidates the one with the shortest text, so that 50 deg is written as 50.
double degreesFor(double radiansValue)
{
    const double estimate = radiansValue / kRadiansPerDegree;
    double best = estimate;
    std::size_t bestLength = std::numeric_limits<std::size_t>::max();
    double up = estimate;
    double down = estimate;
    for (int step = 0; step < 16; ++step) {
        for (const double candidate : {up, down}) {
            if (candidate * kRadiansPerDegree == radiansValue &&
                formatNumber(candidate).size() < bestLength) {
                best = candidate;
                bestLength = formatNumber(candidate).size();
            }
        }
        up = std::nextafter(up, std::numeric_limits<double>::infinity());
        down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    }
    return best;
}

void writeNumbers(
    json::JsonWriter& w, std::string_view key, const double* values, std::size_t count)
{
    w.key(key).beginArray();
    for (std::size_t i = 0; i < count; ++i) {
        w.value(values[i]);
    }
    w.endArray();
}

void writeGains(json::JsonWriter& w, std::string_view key, const Gains& g)
{
    w.key(key).beginObject();
    w.key("kp_n_per_m").vector(g.kp);
    w.key("kd_n_s_per_m").vector(g.kd);
    w.endObject();
}

// Re-indents the writer's compact text: two spaces per level, objects one member per line, arrays
// of numbers or strings on one line. Numbers are rewritten in their shortest exact form (0.4, not
// the writer's 17 digits 0.40000000000000002): the file is meant to be read and edited by people.
std::string indent(const std::string& compact)
{
    std::string out;
    out.reserve(compact.size() * 2);
    int depth = 0;
    std::vector<bool> multiline; // per open bracket
    const auto newline = [&](int level) {
        out += '\n';
        out.append(static_cast<std::size_t>(2 * level), ' ');
    };
    // An array goes on one line when it holds no object and no array.
    const auto simpleArray = [&](std::size_t open) {
        bool inString = false;
        for (std::size_t i = open + 1; i < compact.size(); ++i) {
            const char c = compact[i];
            if (inString) {
                if (c == '\\') {
                    ++i;
                } else if (c == '"') {
                    inString = false;
                }
            } else if (c == '"') {
                inString = true;
            } else if (c == '[' || c == '{') {
                return false;
            } else if (c == ']') {
                return true;
            }
        }
        return true;
    };
    for (std::size_t i = 0; i < compact.size(); ++i) {
        const char c = compact[i];
        if (c == '"') {
            const std::size_t start = i;
            for (++i; compact[i] != '"'; ++i) {
                if (compact[i] == '\\') {
                    ++i;
                }
            }
            out.append(compact, start, i - start + 1);
        } else if (c == '{' || c == '[') {
            const bool empty =
                i + 1 < compact.size() && (compact[i + 1] == '}' || compact[i + 1] == ']');
            const bool multi = !empty && (c == '{' || !simpleArray(i));
            multiline.push_back(multi);
            out += c;
            ++depth;
            if (multi) {
                newline(depth);
            }
        } else if (c == '}' || c == ']') {
            --depth;
            if (multiline.back()) {
                newline(depth);
            }
            multiline.pop_back();
            out += c;
        } else if (c == ',') {
            out += ',';
            if (multiline.back()) {
                newline(depth);
            } else {
                out += ' ';
            }
        } else if (c == ':') {
            out += ": ";
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            const std::size_t end = compact.find_first_of(",]}", i);
            const std::string_view token = std::string_view(compact).substr(i, end - i);
            double v = 0.0;
            const auto parsed = std::from_chars(token.data(), token.data() + token.size(), v);
            out += parsed.ec == std::errc() && parsed.ptr == token.data() + token.size()
                ? formatNumber(v)
                : std::string(token);
            i = end - 1;
        } else {
            out += c;
        }
    }
    out += '\n';
    return out;
}

} // namespace

RobotDescription parseRobotDescription(std::string_view jsonText)
{
    json::Value document;
    try {
        document = json::parse(jsonText);
    } catch (const json::ParseError& e) {
        throw DescriptionError(e.path(), e.problem(), e.line(), e.column());
    }
    return readDescription(document);
}

RobotDescription defaultRobotDescription()
{
    // Parsed once: tests and commands ask for it often, and the text never changes.
    static const RobotDescription builtin = parseRobotDescription(builtinRobotDescriptionJson());
    return builtin;
}

std::string robotDescriptionToJson(const RobotDescription& d)
{
    const GeometryParameters& g = d.geometryParameters;
    json::JsonWriter w;
    w.beginObject();
    w.key("format").value(kFormat);
    w.key("format_version").value(kFormatVersion);
    w.key("name").value(d.name);
    w.key("configuration").value(d.configuration);
    w.key("source").value(d.source);

    w.key("geometry").beginObject();
    writeNumbers(w, "base_radius_m", g.baseRadius.data(), g.baseRadius.size());
    w.key("central_offset_m").value(g.centralOffset);
    w.key("beta2_deg").value(degreesFor(g.beta2));
    w.key("beta3_deg").value(degreesFor(g.beta3));
    writeNumbers(w, "platform_radius_m", g.platformRadius.data(), g.platformRadius.size());
    w.key("alpha2_deg").value(degreesFor(g.alpha2));
    w.key("alpha3_deg").value(degreesFor(g.alpha3));
    w.endObject();

    w.key("bodies").beginObject();
    for (std::size_t b = 0; b < kBodyKeys.size(); ++b) {
        const InertialBody& body = d.bodies[b];
        const Eigen::Matrix3d& i = body.inertia;
        const double inertia[6] = {i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2), i(2, 2)};
        w.key(kBodyKeys[b]).beginObject();
        w.key("mass_kg").value(body.mass);
        w.key("com_m").vector(body.centreOfMass);
        writeNumbers(w, "inertia_kg_m2", inertia, 6);
        w.endObject();
    }
    w.endObject();

    const Limits& l = d.limits;
    w.key("limits").beginObject();
    w.key("strokes_m").beginArray();
    for (const Interval& s : l.strokes) {
        w.beginArray().value(s.min).value(s.max).endArray();
    }
    w.endArray();
    w.key("spherical_cone_deg").value(degreesFor(l.sphericalConeMax));
    w.key("central_u_joint_deg").value(degreesFor(l.centralUJointMax));
    w.key("determinant_min").value(l.determinantMin);
    w.key("ots_angle_min_deg").value(degreesFor(l.otsAngleMin));
    writeNumbers(w, "speed_max_m_s", l.speedMax.data(), l.speedMax.size());
    w.endObject();

    w.key("drives").beginArray();
    for (const Drive& drive : d.drives) {
        w.beginObject();
        w.key("force_per_volt_n").value(drive.forcePerVolt);
        w.key("saturation_v").value(drive.saturationVolts);
        w.key("metres_per_count").value(drive.metresPerCount);
        w.key("reflected_inertia_kg").value(drive.reflectedInertia);
        w.key("current_loop_time_constant_s").value(drive.currentLoopTimeConstant);
        w.key("dac_bits").value(drive.dacBits);
        w.endObject();
    }
    w.endArray();

    w.key("friction").beginArray();
    for (const Friction& f : d.friction) {
        w.beginObject();
        w.key("coulomb_n").value(f.coulomb);
        w.key("viscous_n_s_per_m").value(f.viscous);
        w.key("smoothing_velocity_m_s").value(f.smoothingVelocity);
        if (f.coulombUncertainty > 0.0 || f.viscousUncertainty > 0.0) {
            w.key("coulomb_sd_n").value(f.coulombUncertainty);
            w.key("viscous_sd_n_s_per_m").value(f.viscousUncertainty);
        }
        w.endObject();
    }
    w.endArray();

    w.key("gains").beginObject();
    writeGains(w, "paper", d.paperGains);
    writeGains(w, "lab", d.labGains);
    w.endObject();
    w.key("home_pose").vector(d.homePose);
    w.key("watchdog_timeout_s").value(d.watchdogTimeoutSeconds);

    w.key("proposed").beginObject();
    for (const ProposedValue& p : d.proposed) {
        w.key(p.keyPath).value(p.note);
    }
    w.endObject();

    if (!d.relevantParameters.empty()) {
        const auto& names = gravityParameterNames();
        w.key("relevant_parameters").beginArray();
        for (const RelevantParameter& r : d.relevantParameters) {
            w.beginObject();
            w.key("name").value(r.name);
            w.key("leading").value(names.at(static_cast<std::size_t>(r.leading)));
            w.key("terms").beginArray();
            for (const ParameterTerm& t : r.terms) {
                w.beginObject();
                w.key("parameter").value(names.at(static_cast<std::size_t>(t.parameter)));
                w.key("coefficient").value(t.coefficient);
                w.endObject();
            }
            w.endArray();
            if (r.hasIdentifiedValue) {
                w.key("value").value(r.identifiedValue);
            }
            w.endObject();
        }
        w.endArray();
    }
    w.endObject();
    return indent(w.str());
}

} // namespace genu::model
