#include "tests/support/shipped_protocols.hpp"

#include "core/json/json_writer.hpp"
#include "tests/support/text_file.hpp"

#include <algorithm>
#include <filesystem>

namespace genu::test {

std::vector<ShippedProtocol> shippedProtocols()
{
    std::vector<ShippedProtocol> templates;
    const std::filesystem::path dir =
        std::filesystem::path(GENU_SOURCE_DIR) / "resources" / "protocols";
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".json") {
            continue;
        }
        const json::Value document = json::parse(readTextFile(entry.path().string()));
        ShippedProtocol t;
        t.file = entry.path().filename().string();
        t.version.name = document.find("name")->asString();
        t.version.exercise = document.find("exercise")->asString();
        t.version.mode = document.find("mode")->asString();
        t.version.estimator = document.find("estimator")->asString();
        t.parameters = *document.find("parameters");
        json::JsonWriter w;
        w.value(t.parameters);
        t.version.parameters = w.str();
        templates.push_back(std::move(t));
    }
    std::sort(templates.begin(), templates.end(),
        [](const ShippedProtocol& a, const ShippedProtocol& b) { return a.file < b.file; });
    return templates;
}

} // namespace genu::test
