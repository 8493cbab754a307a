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

} // namespace

std::string json_schema() {
    json kinds = json::array();
    json camera_kinds = json::array();
    for (const auto& k : catalogue()) {
        kinds.push_back(perturbation(k));
        if (k.family == Family::Camera) camera_kinds.push_back(k.name);
    }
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
    json slamfuse_frame = object({{"id", natural()},
                                  {"id_range", pair_of(natural(), natural())},
                                  {"camera", array_of({{"enum", camera_kinds}})},
                                  {"sensor_settings", {{"type", "object"}}}},
                                 {"camera"});
    json slamfuse = object({{"seed", natural()}, {"frames", array_of(slamfuse_frame)}}, {"frames"});
    slamfuse["description"] = "SLAMFuse's own format";
    json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                   {"$id", "slamfuse.fuzz/1"},
                   {"title", "slam-fuzz configuration (docs/fuzz-config.md)"}};
    schema["oneOf"] = json::array({native, slamfuse});
    return schema.dump(2) + "\n";
}

} // namespace slamfuse::fuzz
