#include "fuzz/schema.hpp"

#include "fuzz/catalogue.hpp"

#include <nlohmann/json.hpp>

namespace slamfuse::fuzz {

using json = nlohmann::ordered_json;

namespace {

json number(const ParamSpec& p) {
    return {{"type", p.integer ? "integer" : "number"}, {"minimum", p.min}, {"maximum", p.max}};
}

json object(json properties, json required) {
    return {{"type", "object"},
            {"properties", properties},
            {"required", required},
            {"additionalProperties", false}};
}

json pair_of(json first, json second) {
    return {
        {"type", "array"}, {"prefixItems", json::array({first, second})}, {"minItems", 2}, {"maxItems", 2}};
}

/// A constant, {"ramp": [from, to]} (not for integers), or {"per_frame": ..., "default": ...}.
json parameter(const ParamSpec& p) {
    json forms = json::array({number(p)});
    if (!p.integer) forms.push_back(object({{"ramp", pair_of(number(p), number(p))}}, {"ramp"}));
    json by_id = {{"type", "object"},
                  {"patternProperties", {{"^[0-9]+$", number(p)}}},
                  {"additionalProperties", false}};
    json as_pairs = {{"type", "array"}, {"items", pair_of({{"type", "integer"}, {"minimum", 0}}, number(p))}};
    json per_frame = {{"oneOf", json::array({by_id, as_pairs})}};
    forms.push_back(object({{"per_frame", per_frame}, {"default", number(p)}}, {"per_frame"}));
    return {{"description", p.help}, {"oneOf", forms}};
}

json perturbation(const KindSpec& k) {
    json properties = {{"kind", {{"const", k.name}}}};
    json required = json::array({"kind"});
    for (const auto& p : k.params) {
        properties[p.name] = parameter(p);
        if (p.fallback)
            properties[p.name]["default"] = *p.fallback;
        else
            required.push_back(p.name);
    }
    return {{"description", to_string(k.family) + ": " + k.help},
            {"type", "object"},
            {"properties", properties},
            {"required", required},
            {"additionalProperties", false}};
}

json strings() {
    return {{"oneOf", json::array({json{{"type", "string"}},
                                   json{{"type", "array"}, {"items", {{"type", "string"}}}}})}};
}

json natural() {
    return {{"type", "integer"}, {"minimum", 0}};
}

json array_of(json items) {
    return {{"type", "array"}, {"items", items}};
}

/// SLAMFuse's format: every entry key but id, id_range and sensor_settings is a sensor name with its
/// list of filters; sensor_settings holds per sensor name the fields of SLAMFuse's FilterSettings.
json slamfuse_format() {
    const json number = {{"type", "number"}};
    const json integer = {{"type", "integer"}};
    json fields = {{"mean", number},         {"standard_deviation", number},
                   {"kernel_size", integer}, {"brightness", number},
                   {"contrast", number},     {"density", number},
                   {"saturation", number},   {"width", integer},
                   {"height", integer},      {"value", number}};
    json settings = {{"type", "object"},
                     {"additionalProperties", {{"type", "object"}, {"properties", fields}}}};
    const json id = {{"type", "integer"}, {"minimum", 1}};
    json entry = {{"type", "object"},
                  {"properties", {{"id", id}, {"id_range", pair_of(id, id)}, {"sensor_settings", settings}}},
                  {"additionalProperties", array_of({{"type", "string"}})}};
    return {{"description", "SLAMFuse's own format (frame ids from 1; filters per sensor name)"},
            {"type", "object"},
            {"properties", {{"seed", natural()}, {"frames", array_of(entry)}, {"sensor_settings", settings}}},
            {"required", {"frames"}}};
}

} // namespace

std::string json_schema() {
    json kinds = json::array();
    for (const auto& k : catalogue())
        kinds.push_back(perturbation(k));
    const json seconds = {{"type", "number"}, {"minimum", 0}};
    json every_object = object({{"n", {{"type", "integer"}, {"minimum", 1}}}, {"offset", natural()}}, {"n"});
    json every = {{"oneOf", json::array({json{{"type", "integer"}, {"minimum", 1}}, every_object})}};
    json windows =
        object({{"duration_s", {{"type", "number"}, {"exclusiveMinimum", 0}, {"default", 1}}},
                {"fraction", {{"type", "number"}, {"minimum", 0}, {"maximum", 1}, {"default", 0.1}}}},
               json::array());
    json frames = object({{"ids", array_of(natural())},
                          {"ranges", array_of(pair_of(natural(), natural()))},
                          {"times", array_of(pair_of(seconds, seconds))},
                          {"every", every},
                          {"random_windows", windows}},
                         json::array());
    json perturb = array_of({{"oneOf", kinds}});
    perturb["minItems"] = 1;
    json rule = object({{"name", {{"type", "string"}}},
                        {"sensors", strings()},
                        {"kinds", strings()},
                        {"stereo", {{"enum", {"together", "independent", "left", "right"}}}},
                        {"frames", frames},
                        {"perturb", perturb}},
                       {"perturb"});
    rule["anyOf"] = json::array({json{{"required", {"sensors"}}}, json{{"required", {"kinds"}}}});
    json native =
        object({{"schema", {{"const", "slamfuse.fuzz/1"}}}, {"seed", natural()}, {"rules", array_of(rule)}},
               {"rules"});
    json slamfuse = slamfuse_format();
    json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                   {"$id", "slamfuse.fuzz/1"},
                   {"title", "slam-fuzz configuration (docs/fuzz-config.md)"}};
    schema["oneOf"] = json::array({native, slamfuse});
    return schema.dump(2) + "\n";
}

} // namespace slamfuse::fuzz
