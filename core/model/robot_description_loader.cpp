#include "core/model/robot_description_loader.hpp"

#include "core/json/json_pointer.hpp"
#include "core/json/json_reader.hpp"
#include "core/json/json_value.hpp"
#include "core/model/builtin_robot_description.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/robot_description_format.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>

namespace genu::model {

DescriptionError::DescriptionError(std::string keyPath, std::string problem, int line, int column)
    : std::runtime_error(keyPath.empty() ? problem : keyPath + ": " + problem),
      keyPath_(std::move(keyPath)), problem_(std::move(problem)), line_(line), column_(column)
{
}

namespace {

using json::Node;
using json::numbers;

std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }

Eigen::Vector4d vector4(const Node& node, double (Node::*read)() const)
{
    const std::array<double, 4> a = numbers<4>(node, read);
    return {a[0], a[1], a[2], a[3]};
}

double radians(const Node& node, double (Node::*read)() const)
{
    return (node.*read)() * format::kRadiansPerDegree;
}

// Inertia checks allow this fraction of the trace: the lab publishes inertia rounded to 1e-5 kg
// m^2, which can push a thin rod's principal moments just across the triangle inequality.
constexpr double kInertiaTolerance = 1e-4;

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
    const std::string list = json::shortestNumber(moments[0]) + ", " +
        json::shortestNumber(moments[1]) + ", " + json::shortestNumber(moments[2]);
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
        mass.fail("negative mass " + json::shortestNumber(b.mass));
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
            strokes[k].fail("inverted stroke: min " + json::shortestNumber(s[0]) + " >= max " +
                json::shortestNumber(s[1]));
        }
        l.strokes[k] = {s[0], s[1]};
    }
    l.sphericalConeMax =
        node.member("spherical_cone_deg").inRange(0.0, 180.0) * format::kRadiansPerDegree;
    l.centralUJointMax =
        node.member("central_u_joint_deg").inRange(0.0, 180.0) * format::kRadiansPerDegree;
    l.determinantMin = node.member("determinant_min").positive();
    // The OTS angles are folded into [0, 90] deg, so a threshold of 90 or more flags every pose.
    l.otsAngleMin =
        node.member("ots_angle_min_deg").inRange(0.0, 90.0, true) * format::kRadiansPerDegree;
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
        if (!json::pointerExists(document, m.first)) {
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
    if (format.string() != format::kFormat) {
        format.fail("unsupported format " + quoted(format.string()) + " (expected " +
            quoted(format::kFormat) + ")");
    }
    const Node version = root.member("format_version");
    if (const double v = version.number(); v != format::kFormatVersion) {
        version.fail("unsupported format version " + json::shortestNumber(v) +
            " (this build reads version " + std::to_string(format::kFormatVersion) + ")");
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
    bodies.requireKeys({format::kBodyKeys[0], format::kBodyKeys[1], format::kBodyKeys[2],
        format::kBodyKeys[3], format::kBodyKeys[4], format::kBodyKeys[5], format::kBodyKeys[6],
        format::kBodyKeys[7], format::kBodyKeys[8]});
    for (std::size_t b = 0; b < format::kBodyKeys.size(); ++b) {
        d.bodies[b] = readBody(bodies.member(format::kBodyKeys[b]));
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

} // namespace

RobotDescription parseRobotDescription(std::string_view jsonText)
{
    json::Value document;
    try {
        document = json::parse(jsonText);
    } catch (const json::ParseError& e) {
        throw DescriptionError(e.path(), e.problem(), e.line(), e.column());
    }
    try {
        return readDescription(document);
    } catch (const json::SchemaError& e) {
        throw DescriptionError(e.path(), e.problem(), e.line(), e.column());
    }
}

RobotDescription defaultRobotDescription()
{
    // Parsed once: tests and commands ask for it often, and the text never changes.
    static const RobotDescription builtin = parseRobotDescription(builtinRobotDescriptionJson());
    return builtin;
}

} // namespace genu::model
