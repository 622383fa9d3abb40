#include "hardware/daq/daq_configuration.hpp"

#include "core/json/json_reader.hpp"
#include "core/json/json_value.hpp"
#include "hardware/robot_io.hpp"

#include <fstream>
#include <set>
#include <sstream>

namespace genu::hardware {

namespace {

using json::Node;

constexpr const char* kFormat = "genu-daq-configuration";
constexpr const char* kActuatorNames[4] = {"q13", "q23", "q33", "q42"};
constexpr int kMaxIndex = 65535; // comedi's channels and subdevices

unsigned index(const Node& node) { return static_cast<unsigned>(node.integer(0, kMaxIndex)); }

double sign(const Node& node)
{
    const double s = node.number();
    if (s != 1.0 && s != -1.0) {
        node.fail("expected 1 or -1");
    }
    return s;
}

DaqSubdeviceAddress address(const Node& subdevice)
{
    return {subdevice.member("device").nonEmptyString(), index(subdevice.member("subdevice"))};
}

DaqConfiguration readConfiguration(const Node& document)
{
    const Node format = document.member("format");
    if (format.string() != kFormat) {
        format.fail(std::string("expected \"") + kFormat + "\"");
    }
    const Node version = document.member("format_version");
    if (version.number() != 1.0) {
        version.fail("expected 1");
    }

    DaqConfiguration c;
    const Node subdevices = document.member("subdevices");
    c.analogOutput = address(subdevices.member("analog_output"));
    c.counter = address(subdevices.member("counter"));
    c.digitalOutput = address(subdevices.member("digital_output"));
    c.analogOutputRange = index(subdevices.member("analog_output").member("range"));

    const std::vector<Node> actuators = document.member("actuators").elements(4);
    std::set<unsigned> outputs;
    std::set<unsigned> counters;
    for (std::size_t i = 0; i < 4; ++i) {
        const Node& a = actuators[i];
        const Node name = a.member("name");
        if (name.nonEmptyString() != kActuatorNames[i]) {
            name.fail(std::string("expected \"") + kActuatorNames[i] +
                "\" (the order is q13, q23, q33, q42)");
        }
        DaqActuatorChannels& ch = c.actuators[i];
        ch.analogOutputChannel = index(a.member("analog_output_channel"));
        ch.counterChannel = index(a.member("counter_channel"));
        ch.forceSign = sign(a.member("force_sign"));
        ch.encoderSign = sign(a.member("encoder_sign"));
        ch.homeOffsetMetres = a.member("home_offset_m").number();
        if (!outputs.insert(ch.analogOutputChannel).second) {
            a.member("analog_output_channel").fail("channel used by another actuator");
        }
        if (!counters.insert(ch.counterChannel).second) {
            a.member("counter_channel").fail("channel used by another actuator");
        }
    }

    const Node brakes = document.member("brakes");
    const Node channels = brakes.member("channels");
    const std::vector<Node> brakeChannels = channels.elements();
    if (brakeChannels.empty()) {
        channels.fail("expected a non-empty array of digital output channels");
    }
    std::set<unsigned> digital;
    for (const Node& channel : brakeChannels) {
        const unsigned n = index(channel);
        if (!digital.insert(n).second) {
            channel.fail("channel listed twice");
        }
        c.brakeChannels.push_back(n);
    }
    c.brakeReleaseLevel = brakes.member("release_level").boolean();
    const Node heartbeat = document.member("heartbeat_channel");
    c.heartbeatChannel = index(heartbeat);
    if (digital.count(c.heartbeatChannel) != 0) {
        heartbeat.fail("channel also used by a brake");
    }
    return c;
}

// "daq.json:12:7: " where the file says it, "daq.json: " for what has no place in it.
std::string where(const std::string& name, int line, int column)
{
    return line > 0 ? name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": "
                    : name + ": ";
}

} // namespace

DaqConfiguration parseDaqConfiguration(std::string_view text, const std::string& name)
{
    json::Value document;
    try {
        document = json::parse(text);
    } catch (const json::ParseError& error) {
        throw RobotIoError(where(name, error.line(), error.column()) + error.problem());
    }
    try {
        return readConfiguration(Node(document, ""));
    } catch (const json::SchemaError& error) {
        throw RobotIoError(where(name, error.line(), error.column()) +
            (error.path().empty() ? std::string("/") : error.path()) + ": " + error.problem());
    }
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
