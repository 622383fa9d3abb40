#include "hardware/daq/daq_configuration.hpp"

#include "core/json/json_value.hpp"
#include "hardware/robot_io.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace genu::hardware {

namespace {

constexpr const char* kFormat = "genu-daq-configuration";
constexpr const char* kActuatorNames[4] = {"q13", "q23", "q33", "q42"};

// Reads one document, naming the file and the JSON pointer of the value in every error.
class Reader {
public:
    explicit Reader(const std::string& name) : name_(name) { }

    [[noreturn]] void fail(const std::string& path, const std::string& problem) const
    {
        throw RobotIoError(
            name_ + ": " + (path.empty() ? std::string("/") : path) + ": " + problem);
    }

    const json::Value& member(
        const json::Value& object, const std::string& path, const char* key) const
    {
        if (!object.isObject()) {
            fail(path, "expected an object");
        }
        const json::Value* value = object.find(key);
        if (value == nullptr) {
            fail(path + "/" + key, "missing");
        }
        return *value;
    }

    std::string text(const json::Value& value, const std::string& path) const
    {
        if (!value.isString() || value.asString().empty()) {
            fail(path, "expected a non-empty string");
        }
        return value.asString();
    }

    double number(const json::Value& value, const std::string& path) const
    {
        if (!value.isNumber() || !std::isfinite(value.asNumber())) {
            fail(path, "expected a finite number");
        }
        return value.asNumber();
    }

    unsigned index(const json::Value& value, const std::string& path) const
    {
        if (!value.isNumber()) {
            fail(path, "expected a channel or subdevice number");
        }
        const double n = value.asNumber();
        if (!(n >= 0.0) || n > 65535.0 || std::floor(n) != n) {
            fail(path, "expected an integer from 0 to 65535");
        }
        return static_cast<unsigned>(n);
    }

    double sign(const json::Value& value, const std::string& path) const
    {
        const double s = number(value, path);
        if (s != 1.0 && s != -1.0) {
            fail(path, "expected 1 or -1");
        }
        return s;
    }

    bool boolean(const json::Value& value, const std::string& path) const
    {
        if (!value.isBoolean()) {
            fail(path, "expected true or false");
        }
        return value.asBoolean();
    }

    DaqSubdeviceAddress address(const json::Value& subdevices, const char* key) const
    {
        const std::string path = std::string("/subdevices/") + key;
        const json::Value& value = member(subdevices, "/subdevices", key);
        return {text(member(value, path, "device"), path + "/device"),
            index(member(value, path, "subdevice"), path + "/subdevice")};
    }

private:
    const std::string& name_;
};

} // namespace

DaqConfiguration parseDaqConfiguration(std::string_view text, const std::string& name)
{
    json::Value document;
    try {
        document = json::parse(text);
    } catch (const json::ParseError& error) {
        throw RobotIoError(name + ":" + std::to_string(error.line()) + ":" +
            std::to_string(error.column()) + ": " + error.problem());
    }
    const Reader r(name);
    if (!document.isObject()) {
        r.fail("", "expected an object");
    }
    if (r.text(r.member(document, "", "format"), "/format") != kFormat) {
        r.fail("/format", std::string("expected \"") + kFormat + "\"");
    }
    if (r.number(r.member(document, "", "format_version"), "/format_version") != 1.0) {
        r.fail("/format_version", "expected 1");
    }

    DaqConfiguration c;
    const json::Value& subdevices = r.member(document, "", "subdevices");
    c.analogOutput = r.address(subdevices, "analog_output");
    c.counter = r.address(subdevices, "counter");
    c.digitalOutput = r.address(subdevices, "digital_output");
    c.analogOutputRange = r.index(r.member(r.member(subdevices, "/subdevices", "analog_output"),
                                      "/subdevices/analog_output", "range"),
        "/subdevices/analog_output/range");

    const json::Value& actuators = r.member(document, "", "actuators");
    if (!actuators.isArray() || actuators.asArray().size() != 4) {
        r.fail("/actuators", "expected an array of 4 actuators (q13, q23, q33, q42)");
    }
    std::set<unsigned> outputs;
    std::set<unsigned> counters;
    for (std::size_t i = 0; i < 4; ++i) {
        const json::Value& a = actuators.asArray()[i];
        const std::string path = "/actuators/" + std::to_string(i);
        const std::string actuatorName = r.text(r.member(a, path, "name"), path + "/name");
        if (actuatorName != kActuatorNames[i]) {
            r.fail(path + "/name",
                std::string("expected \"") + kActuatorNames[i] +
                    "\" (the order is q13, q23, q33, q42)");
        }
        DaqActuatorChannels& ch = c.actuators[i];
        ch.analogOutputChannel =
            r.index(r.member(a, path, "analog_output_channel"), path + "/analog_output_channel");
        ch.counterChannel =
            r.index(r.member(a, path, "counter_channel"), path + "/counter_channel");
        ch.forceSign = r.sign(r.member(a, path, "force_sign"), path + "/force_sign");
        ch.encoderSign = r.sign(r.member(a, path, "encoder_sign"), path + "/encoder_sign");
        ch.homeOffsetMetres = r.number(r.member(a, path, "home_offset_m"), path + "/home_offset_m");
        if (!outputs.insert(ch.analogOutputChannel).second) {
            r.fail(path + "/analog_output_channel", "channel used by another actuator");
        }
        if (!counters.insert(ch.counterChannel).second) {
            r.fail(path + "/counter_channel", "channel used by another actuator");
        }
    }

    const json::Value& brakes = r.member(document, "", "brakes");
    const json::Value& channels = r.member(brakes, "/brakes", "channels");
    if (!channels.isArray() || channels.asArray().empty()) {
        r.fail("/brakes/channels", "expected a non-empty array of digital output channels");
    }
    std::set<unsigned> digital;
    for (std::size_t i = 0; i < channels.asArray().size(); ++i) {
        const std::string path = "/brakes/channels/" + std::to_string(i);
        const unsigned channel = r.index(channels.asArray()[i], path);
        if (!digital.insert(channel).second) {
            r.fail(path, "channel listed twice");
        }
        c.brakeChannels.push_back(channel);
    }
    c.brakeReleaseLevel =
        r.boolean(r.member(brakes, "/brakes", "release_level"), "/brakes/release_level");
    c.heartbeatChannel = r.index(r.member(document, "", "heartbeat_channel"), "/heartbeat_channel");
    if (digital.count(c.heartbeatChannel) != 0) {
        r.fail("/heartbeat_channel", "channel also used by a brake");
    }
    return c;
}

DaqConfiguration readDaqConfiguration(const std::string& path)
{
    std::ifstream file(path, std::ios::binary);
    if (!file) {
        throw RobotIoError(path + ": cannot open the DAQ configuration");
    }
    std::ostringstream text;
    text << file.rdbuf();
    return parseDaqConfiguration(text.str(), path);
}

} // namespace genu::hardware
