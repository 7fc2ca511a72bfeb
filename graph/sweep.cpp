// Sweep files: values per input, then the grid or the zip of them.
#include "graph/sweep.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace graph {

namespace {

using Json = nlohmann::ordered_json;

// A value as --set writes it: "0.5", "1,0.5,0", "nearest"; "" when it is neither.
std::string valueText(const Json& v) {
    auto number = [](const Json& x) {
        Json j = x.get<double>();
        return j.dump();
    };
    if (v.is_number() && std::isfinite(v.get<double>())) return number(v);
    if (v.is_string()) return v.get<std::string>();
    if (v.is_array() && v.size() >= 2 && v.size() <= 4) {
        std::string text;
        for (const Json& x : v) {
            if (!x.is_number() || !std::isfinite(x.get<double>())) return "";
            text += (text.empty() ? "" : ",") + number(x);
        }
        return text;
    }
    return "";
}

}  // namespace

Sweep parseSweep(const std::string& text, const std::string& file, std::vector<Diagnostic>& diagnostics) {
    auto fail = [&](const std::string& path, const std::string& message) {
        diagnostics.push_back({Severity::Error, message, "", "", path, file});
    };
    Sweep sweep;
    Json j;
    try {
        j = Json::parse(text);
    } catch (const Json::exception& e) {
        fail("", std::string("malformed JSON: ") + e.what());
        return sweep;
    }
    if (!j.is_object()) {
        fail("", "a sweep file holds an object: {\"mode\": \"grid\" or \"zip\", \"inputs\": {\"node.input\": [values], ...}}");
        return sweep;
    }
    for (const auto& [key, value] : j.items())
        if (key != "mode" && key != "inputs") fail("/" + key, "sweep: unknown field \"" + key + "\" (expected one of: mode, inputs)");
    const std::string mode = j.value("mode", "grid");
    if (mode != "grid" && mode != "zip") fail("/mode", "sweep: unknown mode \"" + mode + "\" (expected one of: grid, zip)");
    auto inputs = j.find("inputs");
    if (inputs == j.end() || !inputs->is_object() || inputs->empty()) {
        fail("/inputs", "sweep: \"inputs\" must be an object of \"node.input\": values");
        return sweep;
    }
    // Each input's values, as override texts.
    std::vector<std::vector<Override>> axes;
    for (const auto& [key, values] : inputs->items()) {
        const std::string path = "/inputs/" + key;
        std::vector<std::string> texts;
        if (values.is_array()) {
            for (size_t i = 0; i < values.size(); ++i) {
                texts.push_back(valueText(values[i]));
                if (texts.back().empty())
                    fail(path + "/" + std::to_string(i), "sweep: \"" + key + "\": a value must be a number, 2 to 4 numbers or a string");
            }
        } else if (values.is_object() && values.contains("from") && values.contains("to") && values.contains("steps") &&
                   values["from"].is_number() && values["to"].is_number() && values["steps"].is_number_integer() &&
                   values["steps"].get<long long>() >= 1 && values["steps"].get<long long>() <= static_cast<long long>(kMaxSweepPoints)) {
            const double from = values["from"].get<double>(), to = values["to"].get<double>();
            const long long steps = values["steps"].get<long long>();
            for (long long k = 0; k < steps; ++k)
                texts.push_back(valueText(Json(steps == 1 ? from : from + (to - from) * static_cast<double>(k) / static_cast<double>(steps - 1))));
        } else {
            fail(path, "sweep: \"" + key + "\" must be a list of values or {\"from\": a, \"to\": b, \"steps\": n} (n >= 1)");
            continue;
        }
        if (texts.empty()) fail(path, "sweep: \"" + key + "\" has no values");
        std::vector<Override> axis;
        for (const std::string& value : texts) {
            std::string error;
            std::optional<Override> o = parseOverride(key + "=" + value, &error);
            if (!o) {
                fail(path, "sweep: " + error);
                break;
            }
            axis.push_back(std::move(*o));
        }
        axes.push_back(std::move(axis));
    }
    if (hasErrors(diagnostics)) return sweep;
    if (mode == "zip") {
        for (size_t a = 1; a < axes.size(); ++a)
            if (axes[a].size() != axes[0].size()) {
                fail("/inputs", "sweep: zip needs lists of one length; \"" + axes[0][0].node + "." + axes[0][0].name + "\" has " +
                                    std::to_string(axes[0].size()) + " values, \"" + axes[a][0].node + "." + axes[a][0].name +
                                    "\" " + std::to_string(axes[a].size()));
                return sweep;
            }
        for (size_t i = 0; i < axes[0].size(); ++i) {
            std::vector<Override> point;
            for (const auto& axis : axes) point.push_back(axis[i]);
            sweep.points.push_back(std::move(point));
        }
        return sweep;
    }
    size_t total = 1;
    for (const auto& axis : axes) {
        if (total > kMaxSweepPoints / axis.size()) {
            fail("/inputs", "sweep: the grid has more than " + std::to_string(kMaxSweepPoints) + " points");
            return sweep;
        }
        total *= axis.size();
    }
    for (size_t index = 0; index < total; ++index) {
        std::vector<Override> point(axes.size());
        size_t rest = index;
        for (size_t a = axes.size(); a-- > 0;) {  // the last input varies fastest
            point[a] = axes[a][rest % axes[a].size()];
            rest /= axes[a].size();
        }
        sweep.points.push_back(std::move(point));
    }
    return sweep;
}

}  // namespace graph
