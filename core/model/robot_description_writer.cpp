// robotDescriptionToJson() (core/model/robot_description_loader.hpp): the description as the file
// a researcher reads and edits, which parseRobotDescription() reads back to the same description.
#include "core/json/json_reader.hpp"
#include "core/json/json_writer.hpp"
#include "core/model/gravity_parameter_names.hpp"
#include "core/model/robot_description_format.hpp"
#include "core/model/robot_description_loader.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <string>

namespace genu::model {

namespace {

// Degrees that convert back to exactly these radians (the file holds degrees, the value radians);
// of the candidates the one with the shortest text, so that 50 deg is written as 50.
double degreesFor(double radiansValue)
{
    const double estimate = radiansValue / format::kRadiansPerDegree;
    double best = estimate;
    std::size_t bestLength = std::numeric_limits<std::size_t>::max();
    double up = estimate;
    double down = estimate;
    for (int step = 0; step < 16; ++step) {
        for (const double candidate : {up, down}) {
            if (candidate * format::kRadiansPerDegree == radiansValue &&
                json::shortestNumber(candidate).size() < bestLength) {
                best = candidate;
                bestLength = json::shortestNumber(candidate).size();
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
                ? json::shortestNumber(v)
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

std::string robotDescriptionToJson(const RobotDescription& d)
{
    const GeometryParameters& g = d.geometryParameters;
    json::JsonWriter w;
    w.beginObject();
    w.key("format").value(format::kFormat);
    w.key("format_version").value(format::kFormatVersion);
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
    for (std::size_t b = 0; b < format::kBodyKeys.size(); ++b) {
        const InertialBody& body = d.bodies[b];
        const Eigen::Matrix3d& i = body.inertia;
        const double inertia[6] = {i(0, 0), i(0, 1), i(0, 2), i(1, 1), i(1, 2), i(2, 2)};
        w.key(format::kBodyKeys[b]).beginObject();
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
