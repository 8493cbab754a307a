#include "algorithm/params.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace slamfuse::algorithm {

std::string to_string(ParamType type) {
    switch (type) {
    case ParamType::Integer:
        return "integer";
    case ParamType::Number:
        return "number";
    case ParamType::Flag:
        return "flag";
    case ParamType::Choice:
        return "choice";
    case ParamType::Text:
        return "text";
    }
    return "?";
}

bool Range::contains(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
}

std::string Range::to_string() const {
    const auto end = [](double v) {
        return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : format_number(v);
    };
    std::string text(min_open || std::isinf(min) ? "(" : "[");
    text += end(min);
    text += ", ";
    text += end(max);
    text += max_open || std::isinf(max) ? ")" : "]";
    return text;
}

Range any() {
    return {};
}
Range at_least(double min) {
    return {.min = min};
}
Range above(double min) {
    return {.min = min, .min_open = true};
}
Range between(double min, double max) {
    return {.min = min, .max = max};
}
Range above_up_to(double min, double max) {
    return {.min = min, .max = max, .min_open = true};
}

std::string format_number(double v) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

namespace {
std::string quoted(const std::string& name, const std::string& text) {
    return "parameter " + (name.empty() ? std::string() : name + " ") + "= '" + text + "'";
}
} // namespace

long long parse_integer(const std::string& name, const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE)
        throw UsageError(quoted(name, text) + " is not an integer");
    return v;
}

double parse_number(const std::string& name, const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw UsageError(quoted(name, text) + " is not a number");
    return v;
}

bool parse_flag(const std::string& name, const std::string& text) {
    if (text == "true" || text == "1" || text == "yes") return true;
    if (text == "false" || text == "0" || text == "no") return false;
    throw UsageError(quoted(name, text) + " is not true/false");
}

namespace {

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words)
        out += (out.empty() ? "" : ", ") + w;
    return out;
}

} // namespace

void check_value(const ParamSpec& spec, const std::string& text) {
    double v = 0;
    switch (spec.type) {
    case ParamType::Integer:
        v = static_cast<double>(parse_integer(spec.name, text));
        if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
            throw UsageError(quoted(spec.name, text) + " is out of range " + spec.range.to_string());
        break;
    case ParamType::Number:
        if (std::find(spec.choices.begin(), spec.choices.end(), text) != spec.choices.end()) return; // "auto"
        v = parse_number(spec.name, text);
        break;
    case ParamType::Flag:
        parse_flag(spec.name, text);
        return;
    case ParamType::Choice:
        if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end())
            throw UsageError(quoted(spec.name, text) + " is not one of " + join(spec.choices));
        return;
    case ParamType::Text:
        return;
    }
    if (!spec.range.contains(v))
        throw UsageError(quoted(spec.name, text) + " is out of range " + spec.range.to_string());
}

ParamValues resolve_params(const std::vector<ParamSpec>& specs, const ParamValues& given,
                           const std::string& algorithm_name) {
    ParamValues values;
    for (const ParamSpec& spec : specs)
        values[spec.name] = spec.default_value;
    for (const auto& [key, value] : given) {
        const auto spec = std::find_if(specs.begin(), specs.end(),
                                       [&name = key](const ParamSpec& s) { return s.name == name; });
        if (spec == specs.end()) {
            std::vector<std::string> declared;
            for (const ParamSpec& s : specs)
                declared.push_back(s.name);
            throw UsageError("algorithm '" + algorithm_name + "' has no parameter '" + key +
                             "' (it has: " + (declared.empty() ? "none" : join(declared)) + ")");
        }
        try {
            check_value(*spec, value);
        } catch (const UsageError& e) {
            throw UsageError(algorithm_name + ": " + e.what());
        }
        values[key] = value;
    }
    return values;
}

} // namespace slamfuse::algorithm
