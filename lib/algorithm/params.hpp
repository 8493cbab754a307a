#pragma once
// An algorithm's parameters, stated once: a table that binds each parameter (name, type, range, doc) to a
// field of the algorithm's config struct, whose default member initialisers are the defaults. From the
// table come `slam-run --list` (text, JSON, Markdown), the checking of `--param` and config-file values,
// and the config struct itself. Values travel as text (the adapter protocol sends them so): numbers in
// their shortest round-trip spelling, flags as true/false, choices by name.
#include "errors/errors.hpp"

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace slamfuse::algorithm {

enum class ParamType { Integer, Number, Flag, Choice, Text };
std::string to_string(ParamType type);

/// Bounds of a numeric parameter; each end closed (>=, <=) or open (>, <).
struct Range {
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false, max_open = false;
    bool contains(double v) const;
    std::string to_string() const; // "[1, 99]", "(0, inf)"
};
Range any();
Range at_least(double min);
Range above(double min);
Range between(double min, double max);     // [min, max]
Range above_up_to(double min, double max); // (min, max]

/// One parameter as every consumer sees it.
struct ParamSpec {
    std::string name;
    ParamType type = ParamType::Text;
    std::string default_value;        // text, as values travel
    Range range;                      // Integer and Number
    std::vector<std::string> choices; // Choice
    std::string help;
};

/// Parameter values by name, as text: after resolve_params, every declared name is present and valid.
using ParamValues = std::map<std::string, std::string>;

/// Defaults overlaid with `given`, each value checked against its spec (type, range, choice). An
/// undeclared name or a bad value is a UsageError naming the algorithm, the parameter and what is allowed.
ParamValues resolve_params(const std::vector<ParamSpec>& specs, const ParamValues& given,
                           const std::string& algorithm_name);

/// Throws UsageError unless `text` is a valid value of `spec` (its type, range or choices).
void check_value(const ParamSpec& spec, const std::string& text);

/// Text spellings of values: parse_* throw UsageError naming `name`.
std::string format_number(double v); // shortest text that reads back to v
long long parse_integer(const std::string& name, const std::string& text);
double parse_number(const std::string& name, const std::string& text);
bool parse_flag(const std::string& name, const std::string& text); // true/false/1/0/yes/no

/// A field reached through members: field(&Config::odometry, &OdometryConfig::features,
/// &FeatureConfig::edges) is config.odometry.features.edges.
template <class Object, class Member, class... Members>
auto& member_of(Object& object, Member member, Members... rest) {
    if constexpr (sizeof...(Members) == 0)
        return object.*member;
    else
        return member_of(object.*member, rest...);
}
template <class... Members> auto field(Members... members) {
    return [members...](auto& config) -> auto& {
        return member_of(config, members...);
    };
}

/// The table for one config struct. Each row binds a name to a field of `Config` (a member pointer, or a
/// callable from `Config&` to the field, as field() makes); the default is the field's value in a
/// default-constructed Config. `check` adds a rule over several fields (throw UsageError from it).
template <class Config> class ParamTable {
  public:
    template <class Field> ParamTable& integer(std::string name, Field field, Range range, std::string help) {
        return add({std::move(name),
                    ParamType::Integer,
                    std::to_string(default_of(field)),
                    range,
                    {},
                    std::move(help)},
                   [field](Config& c, const std::string& v) {
                       std::invoke(field, c) = static_cast<int>(parse_integer({}, v));
                   });
    }
    template <class Field> ParamTable& number(std::string name, Field field, Range range, std::string help) {
        return add({std::move(name),
                    ParamType::Number,
                    format_number(default_of(field)),
                    range,
                    {},
                    std::move(help)},
                   [field](Config& c, const std::string& v) { std::invoke(field, c) = parse_number({}, v); });
    }
    /// A number, or the word "auto" (the field empty: the algorithm decides).
    template <class Field>
    ParamTable& number_or_auto(std::string name, Field field, Range range, std::string help) {
        const std::optional<double> fallback = default_of(field);
        return add({std::move(name),
                    ParamType::Number,
                    fallback ? format_number(*fallback) : "auto",
                    range,
                    {"auto"},
                    std::move(help)},
                   [field](Config& c, const std::string& v) {
                       std::invoke(field, c) =
                           v == "auto" ? std::nullopt : std::optional(parse_number({}, v));
                   });
    }
    template <class Field> ParamTable& flag(std::string name, Field field, std::string help) {
        return add(
            {std::move(name), ParamType::Flag, default_of(field) ? "true" : "false", {}, {}, std::move(help)},
            [field](Config& c, const std::string& v) { std::invoke(field, c) = parse_flag({}, v); });
    }
    template <class Field> ParamTable& text(std::string name, Field field, std::string help) {
        return add({std::move(name), ParamType::Text, default_of(field), {}, {}, std::move(help)},
                   [field](Config& c, const std::string& v) { std::invoke(field, c) = v; });
    }
    /// An enum (or any value type) chosen by name from `options`.
    template <class T, class Field>
    ParamTable& choice(std::string name, Field field, std::vector<std::pair<std::string, T>> options,
                       std::string help) {
        ParamSpec spec{std::move(name), ParamType::Choice, {}, {}, {}, std::move(help)};
        for (const auto& [label, value] : options) {
            spec.choices.push_back(label);
            if (value == default_of(field)) spec.default_value = label;
        }
        return add(std::move(spec), [field, options](Config& c, const std::string& v) {
            for (const auto& [label, value] : options)
                if (label == v) std::invoke(field, c) = value;
        });
    }
    ParamTable& check(std::function<void(const Config&)> rule) {
        checks_.push_back(std::move(rule));
        return *this;
    }

    const std::vector<ParamSpec>& specs() const { return specs_; }

    /// The config for values that resolve_params has checked (every name present and valid, so the setters'
    /// parsing cannot fail here).
    Config bind(const ParamValues& values) const {
        Config config;
        for (std::size_t i = 0; i < specs_.size(); ++i)
            setters_[i](config, values.at(specs_[i].name));
        for (const auto& rule : checks_)
            rule(config);
        return config;
    }

  private:
    using Setter = std::function<void(Config&, const std::string&)>;
    template <class Field> static auto default_of(Field field) {
        Config defaults;
        return std::decay_t<decltype(std::invoke(field, defaults))>(std::invoke(field, defaults));
    }
    ParamTable& add(ParamSpec spec, Setter setter) {
        specs_.push_back(std::move(spec));
        setters_.push_back(std::move(setter));
        return *this;
    }

    std::vector<ParamSpec> specs_;
    std::vector<Setter> setters_;
    std::vector<std::function<void(const Config&)>> checks_;
};

} // namespace slamfuse::algorithm
