#include "eval/compare.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace slamfuse::eval {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<CompareColumn>& compare_columns() {
    static const std::vector<CompareColumn> columns{
        {"pairs", "", "/pairs"},
        {"ape_rmse", "m", "/ape/trans/rmse"},
        {"ape_mean", "m", "/ape/trans/mean"},
        {"ape_median", "m", "/ape/trans/median"},
        {"ape_std", "m", "/ape/trans/std"},
        {"ape_max", "m", "/ape/trans/max"},
        {"ape_rot_rmse", "deg", "/ape/rot_deg/rmse"},
        {"rpe_rmse", "m", "/rpe/trans/rmse"},
        {"rpe_mean", "m", "/rpe/trans/mean"},
        {"rpe_rot_rmse", "deg", "/rpe/rot_deg/rmse"},
        {"kitti_t_err", "%", "/kitti/t_err_pct"},
        {"kitti_r_err", "deg/100m", "/kitti/r_err_deg_per_100m"},
        {"fps", "", "/timing/fps"},
        {"peak_rss", "MiB", "/memory/peak_rss_mb"},
        {"failed", "", "/failure/failed"},
    };
    return columns;
}

namespace {

std::vector<double> series(const json& j, const char* pointer) {
    std::vector<double> out;
    const json::json_pointer p(pointer);
    if (!j.contains(p)) return out;
    for (const json& v : j.at(p))
        out.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
    return out;
}

ComparedRun read_one(const std::string& label, const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot read");
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception& e) {
        throw std::runtime_error(path + ": not JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains("schema") || !j["schema"].is_string() ||
        j["schema"].get<std::string>().rfind("slamfuse.eval/", 0) != 0)
        throw std::runtime_error(path + ": not a slam-eval result (no \"schema\": \"slamfuse.eval/...\")");
    ComparedRun run{label, path, {}, {}, {}, {}, {}, "", "", "", ""};
    for (const CompareColumn& c : compare_columns()) {
        const json::json_pointer p(c.json_pointer);
        std::optional<double> v;
        if (j.contains(p)) {
            const json& x = j.at(p);
            if (x.is_boolean()) v = x.get<bool>() ? 1.0 : 0.0;
            if (x.is_number()) v = x.get<double>();
        }
        run.values.push_back(v);
    }
    try {
        run.time_s = series(j, "/errors/time_s");
        run.ape_trans_m = series(j, "/errors/ape_trans_m");
        run.rpe_time_s = series(j, "/errors/rpe_time_s");
        run.rpe_trans_m = series(j, "/errors/rpe_trans_m");
    } catch (const json::exception& e) {
        throw std::runtime_error(path + ": bad \"errors\" series: " + e.what());
    }
    if (j.contains("settings")) run.settings = j["settings"].dump();
    const auto joined = [&](const char* pointer, const char* separator) {
        std::string out;
        const json::json_pointer p(pointer);
        if (j.contains(p) && j.at(p).is_array())
            for (const json& v : j.at(p))
                if (v.is_string()) out += (out.empty() ? "" : separator) + v.get<std::string>();
        return out;
    };
    run.algorithm = joined("/stream/algorithms", ",");
    run.perturbation = joined("/stream/perturbations", "; ");
    if (j.contains("stream") && j["stream"].value("dataset", "") != "")
        run.dataset = j["stream"].value("dataset", "") + "/" + j["stream"].value("sequence", "");
    return run;
}

std::string format_value(const std::optional<double>& v, TableFormat f) {
    if (!v) return f == TableFormat::Csv ? "" : f == TableFormat::Latex ? "--" : "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, f == TableFormat::Csv ? "%.17g" : "%.6g", *v);
    return buf;
}

std::string latex_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        if (std::string("&%$#_{}").find(ch) != std::string::npos) out += '\\';
        if (ch == '~' || ch == '^' || ch == '\\') {
            out += ch == '~' ? "\\textasciitilde{}" : ch == '^' ? "\\textasciicircum{}" : "\\textbackslash{}";
            continue;
        }
        out += ch;
    }
    return out;
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (char ch : s)
        out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
}

} // namespace

Comparison read_results(const std::vector<std::string>& arguments) {
    std::vector<std::pair<std::string, std::string>> named; // label ("" = from the path), path
    for (const std::string& a : arguments) {
        const std::size_t eq = a.find('=');
        if (eq != std::string::npos && eq > 0 && !fs::exists(a))
            named.emplace_back(a.substr(0, eq), a.substr(eq + 1));
        else
            named.emplace_back("", a);
    }
    std::map<std::string, int> stems;
    for (const auto& [label, path] : named)
        if (label.empty()) ++stems[fs::path(path).stem().string()];
    Comparison c;
    for (const auto& [label, path] : named) {
        std::string name = label;
        if (name.empty()) {
            const fs::path p(path);
            name = stems[p.stem().string()] > 1 && !p.parent_path().filename().empty()
                       ? p.parent_path().filename().string()
                       : p.stem().string();
        }
        c.runs.push_back(read_one(name, path));
    }
    // Settings that differ from the first run's, by key path ("align/method: "sim3" (orb: "se3")").
    const auto flat = [](const std::string& settings) {
        return settings.empty() ? json::object() : json::parse(settings).flatten();
    };
    const json first = flat(c.runs.front().settings);
    for (std::size_t k = 1; k < c.runs.size(); ++k) {
        const json mine = flat(c.runs[k].settings);
        std::string differ;
        const auto add = [&](const std::string& key, const std::string& text) {
            differ += (differ.empty() ? "" : ", ") + key.substr(1) + ": " + text;
        };
        for (const auto& [key, value] : mine.items())
            if (!first.contains(key) || first[key] != value)
                add(key, value.dump() + " (" + c.runs.front().label + ": " +
                             (first.contains(key) ? first[key].dump() : "none") + ")");
        for (const auto& [key, value] : first.items())
            if (!mine.contains(key)) add(key, "none (" + c.runs.front().label + ": " + value.dump() + ")");
        if (!differ.empty())
            c.warnings.push_back(c.runs[k].label + " was computed with other settings than " +
                                 c.runs.front().label + ": " + differ);
    }
    return c;
}

TableFormat table_format_from_string(const std::string& name) {
    if (name == "text") return TableFormat::Text;
    if (name == "csv") return TableFormat::Csv;
    if (name == "markdown" || name == "md") return TableFormat::Markdown;
    if (name == "latex" || name == "tex") return TableFormat::Latex;
    throw std::invalid_argument("unknown table format '" + name + "' (text, csv, markdown, latex)");
}

std::string comparison_table(const Comparison& c, TableFormat f) {
    const auto& columns = compare_columns();
    const auto any = [&](std::string ComparedRun::*field) {
        return std::any_of(c.runs.begin(), c.runs.end(),
                           [&](const ComparedRun& r) { return !(r.*field).empty(); });
    };
    const std::pair<const char*, std::string ComparedRun::*> texts[] = {
        {"algorithm", &ComparedRun::algorithm},
        {"dataset", &ComparedRun::dataset},
        {"perturbation", &ComparedRun::perturbation}};
    std::vector<std::string> head{"run"}, keys{"run"};
    for (const auto& [name, field] : texts)
        if (any(field)) head.push_back(name), keys.push_back(name);
    const std::size_t first_number = head.size();
    for (const CompareColumn& col : columns) {
        head.push_back(col.unit.empty() ? col.name : col.name + " (" + col.unit + ")");
        keys.push_back(col.name);
    }
    std::vector<std::vector<std::string>> rows;
    for (const ComparedRun& r : c.runs) {
        std::vector<std::string> row{r.label};
        for (const auto& [name, field] : texts)
            if (any(field)) row.push_back(r.*field);
        for (const auto& v : r.values)
            row.push_back(format_value(v, f));
        rows.push_back(row);
    }
    std::ostringstream o;
    switch (f) {
    case TableFormat::Csv:
        for (std::size_t k = 0; k < keys.size(); ++k)
            o << (k ? "," : "") << csv_field(keys[k]);
        o << '\n';
        for (const auto& row : rows) {
            for (std::size_t k = 0; k < row.size(); ++k)
                o << (k ? "," : "") << csv_field(row[k]);
            o << '\n';
        }
        break;
    case TableFormat::Markdown:
        for (const auto& h : head)
            o << "| " << h << " ";
        o << "|\n";
        for (std::size_t k = 0; k < head.size(); ++k)
            o << (k < first_number ? "|---" : "|---:");
        o << "|\n";
        for (const auto& row : rows) {
            for (const auto& cell : row)
                o << "| " << cell << " ";
            o << "|\n";
        }
        break;
    case TableFormat::Latex:
        o << "\\begin{tabular}{" << std::string(first_number, 'l')
          << std::string(head.size() - first_number, 'r') << "}\n\\hline\n";
        for (std::size_t k = 0; k < head.size(); ++k)
            o << (k ? " & " : "") << latex_escape(head[k]);
        o << " \\\\\n\\hline\n";
        for (const auto& row : rows) {
            for (std::size_t k = 0; k < row.size(); ++k)
                o << (k ? " & " : "") << latex_escape(row[k]);
            o << " \\\\\n";
        }
        o << "\\hline\n\\end{tabular}\n";
        break;
    case TableFormat::Text: {
        std::vector<std::size_t> width(head.size());
        for (std::size_t k = 0; k < head.size(); ++k) {
            width[k] = head[k].size();
            for (const auto& row : rows)
                width[k] = std::max(width[k], row[k].size());
        }
        const auto line = [&](const std::vector<std::string>& cells) {
            for (std::size_t k = 0; k < cells.size(); ++k) {
                const std::string pad(width[k] - cells[k].size(), ' ');
                o << (k ? "  " : "") << (k >= first_number ? pad + cells[k] : cells[k] + pad);
            }
            o << '\n';
        };
        line(head);
        for (const auto& row : rows)
            line(row);
        break;
    }
    }
    return o.str();
}

} // namespace slamfuse::eval
