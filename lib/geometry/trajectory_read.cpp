#include "geometry/trajectory_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace slamfuse::geometry {

namespace {

__extension__ typedef __int128 Int128;

/// The whole file, read in one call into a string of its size (no regrowth).
std::string read_text(const std::string& path) {
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (!file) throw TrajectoryError(path + ": cannot open");
    std::string text;
    if (std::fseek(file, 0, SEEK_END) == 0) {
        const long size = std::ftell(file);
        std::rewind(file);
        if (size > 0) text.resize(static_cast<std::size_t>(size));
    }
    std::size_t n = std::fread(text.data(), 1, text.size(), file);
    text.resize(n);
    char block[1 << 12]; // a file that grew, or a stream without a size
    for (std::size_t more; (more = std::fread(block, 1, sizeof block, file)) > 0;)
        text.append(block, more);
    const bool failed = std::ferror(file);
    std::fclose(file);
    if (failed) throw TrajectoryError(path + ": cannot read");
    return text;
}

[[noreturn]] void fail(const std::string& name, std::size_t line, const std::string& what) {
    throw TrajectoryError(name + ":" + std::to_string(line) + ": " + what);
}

/// The fields of a line: the first kMaxFields kept, all counted (no allocation per line).
struct Fields {
    static constexpr std::size_t kMaxFields = 16;
    std::string_view field[kMaxFields];
    std::size_t count = 0;
    std::size_t size() const { return count; }
    std::string_view operator[](std::size_t i) const { return field[i]; }
    void add(std::string_view f) {
        if (count < kMaxFields) field[count] = f;
        ++count;
    }
};

/// Splits a line into fields at whitespace, or at commas (with optional spaces) when `csv`.
Fields split(std::string_view line, bool csv) {
    Fields fields;
    std::size_t i = 0;
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (i < line.size()) {
        while (i < line.size() && space(line[i]))
            ++i;
        if (i >= line.size()) break;
        std::size_t j = i;
        if (csv) {
            while (j < line.size() && line[j] != ',')
                ++j;
            std::size_t end = j;
            while (end > i && space(line[end - 1]))
                --end;
            fields.add(line.substr(i, end - i));
            i = j + 1;
            if (j == line.size()) break;
        } else {
            while (j < line.size() && !space(line[j]))
                ++j;
            fields.add(line.substr(i, j - i));
            i = j;
        }
    }
    return fields;
}

bool is_data_line(std::string_view line) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    return first != std::string_view::npos && line[first] != '#';
}

/// Calls f(line_number, line) for each data line.
template <class F> void for_each_data_line(std::string_view text, F&& f) {
    std::size_t number = 0, start = 0;
    while (start <= text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        ++number;
        const std::string_view line = text.substr(start, end - start);
        if (is_data_line(line)) f(number, line);
        if (end == text.size()) break;
        start = end + 1;
    }
}

double parse_double(std::string_view s, const std::string& name, std::size_t line) {
    double v = 0;
    const char* first = s.data();
    if (!s.empty() && s[0] == '+') ++first;
    const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v))
        fail(name, line, "not a number: '" + std::string(s) + "'");
    return v;
}

Eigen::Quaterniond checked_quaternion(double w, double x, double y, double z, const std::string& name,
                                      std::size_t line, const ReadOptions& options) {
    Eigen::Quaterniond q(w, x, y, z);
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormLimit)
        fail(name, line, "quaternion norm " + std::to_string(norm) + " is not 1");
    if (std::abs(norm - 1.0) > kQuaternionNormWarn && options.warnings)
        options.warnings->push_back(name + ":" + std::to_string(line) + ": quaternion norm " +
                                    std::to_string(norm) + " normalised");
    return q.normalized();
}

} // namespace

std::string to_string(TrajectoryFormat format) {
    switch (format) {
    case TrajectoryFormat::Auto:
        return "auto";
    case TrajectoryFormat::Tum:
        return "tum";
    case TrajectoryFormat::Kitti:
        return "kitti";
    case TrajectoryFormat::Euroc:
        return "euroc";
    }
    return "?";
}

TrajectoryFormat trajectory_format_from_string(const std::string& name) {
    for (auto f :
         {TrajectoryFormat::Auto, TrajectoryFormat::Tum, TrajectoryFormat::Kitti, TrajectoryFormat::Euroc})
        if (to_string(f) == name) return f;
    throw std::invalid_argument("unknown trajectory format '" + name + "' (auto, tum, kitti, euroc)");
}

namespace {
Int128 parse_scaled_wide(std::string_view s) {
    const auto bad = [&] { return std::invalid_argument("not a number: '" + std::string(s) + "'"); };
    std::size_t i = 0;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    Int128 digits = 0;
    int exponent = 0, significant = 0;
    bool any = false, point = false;
    for (; i < s.size(); ++i) {
        const char c = s[i];
        if (c == '.' && !point) {
            point = true;
        } else if (c >= '0' && c <= '9') {
            any = true;
            if (significant < 30) {
                digits = digits * 10 + (c - '0');
                if (digits != 0) ++significant;
                if (point) --exponent;
            } else if (!point) {
                ++exponent; // digits beyond 30 significant ones only scale the value
            }
        } else {
            break;
        }
    }
    if (!any) throw bad();
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        int e = 0;
        const char* first = s.data() + i + 1;
        if (first < s.data() + s.size() && *first == '+') ++first;
        const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), e);
        if (ec != std::errc() || ptr != s.data() + s.size()) throw bad();
        // Beyond +-10^6 only the verdict (out of range, or 0) is left to find; clamped, the sum cannot
        // overflow (|exponent| is at most the text's length).
        exponent += std::clamp(e, -1'000'000, 1'000'000);
    } else if (i != s.size()) {
        throw bad();
    }
    exponent += 9;
    if (digits == 0) return 0;
    if (exponent > 40) throw std::invalid_argument("number out of range: '" + std::string(s) + "'");
    if (exponent < -40) return 0; // at most 30 significant digits: below 10^-10 of the unit after scaling
    const Int128 limit = Int128(1) << 100;
    for (; exponent > 0; --exponent) {
        digits *= 10;
        if (digits > limit) throw std::invalid_argument("number out of range: '" + std::string(s) + "'");
    }
    for (; exponent < 0; ++exponent) {
        if (exponent == -1)
            digits = (digits + 5) / 10; // round half up on the last digit dropped
        else
            digits /= 10;
    }
    return negative ? -digits : digits;
}
} // namespace

std::int64_t parse_scaled_1e9(std::string_view s) {
    const Int128 v = parse_scaled_wide(s);
    if (v > Int128(INT64_MAX) || v < -Int128(INT64_MAX))
        throw std::invalid_argument("number out of range: '" + std::string(s) + "'");
    return static_cast<std::int64_t>(v);
}

TrajectoryFormat detect_format(std::string_view text, const std::string& name) {
    TrajectoryFormat found = TrajectoryFormat::Auto;
    std::size_t first_line = 0;
    bool done = false;
    for_each_data_line(text, [&](std::size_t number, std::string_view line) {
        if (done) return;
        done = true;
        first_line = number;
        if (line.find(',') != std::string_view::npos) {
            found = TrajectoryFormat::Euroc;
            return;
        }
        const std::size_t n = split(line, false).size();
        if (n == 8)
            found = TrajectoryFormat::Tum;
        else if (n == 12)
            found = TrajectoryFormat::Kitti;
        else
            fail(name, number,
                 "cannot detect the format: " + std::to_string(n) +
                     " columns (TUM has 8, KITTI 12; EuRoC CSV is comma-separated); give "
                     "--gt-format/--est-format");
    });
    if (!done) throw TrajectoryError(name + ": no poses in the file");
    (void)first_line;
    return found;
}

std::vector<std::int64_t> read_times(const std::string& path) {
    const std::string text = read_text(path);
    std::vector<std::int64_t> stamps;
    for_each_data_line(text, [&](std::size_t number, std::string_view line) {
        const auto fields = split(line, false);
        if (fields.size() != 1)
            fail(path, number,
                 "expected one time in seconds, got " + std::to_string(fields.size()) + " columns");
        try {
            stamps.push_back(parse_scaled_1e9(fields[0]));
        } catch (const std::invalid_argument& e) {
            fail(path, number, e.what());
        }
    });
    return stamps;
}

Trajectory parse_trajectory(std::string_view text, const std::string& name, const ReadOptions& options) {
    const TrajectoryFormat format =
        options.format == TrajectoryFormat::Auto ? detect_format(text, name) : options.format;
    Trajectory traj;
    traj.source = name;
    const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
    traj.poses.reserve(lines);
    traj.lines.reserve(lines);
    if (format != TrajectoryFormat::Kitti) traj.stamps_ns.reserve(lines);
    const bool csv = format == TrajectoryFormat::Euroc;
    const std::size_t columns = format == TrajectoryFormat::Kitti ? 12 : 8;
    int stamps_in_ns = format == TrajectoryFormat::Euroc ? 1 : -1; // -1: decided on the first line
    std::size_t previous_line = 0;
    for_each_data_line(text, [&](std::size_t number, std::string_view line) {
        const auto f = split(line, csv);
        if (f.size() < columns || (format == TrajectoryFormat::Tum && f.size() != columns) ||
            (format == TrajectoryFormat::Kitti && f.size() != columns))
            fail(name, number,
                 "expected " + std::to_string(columns) + " " + to_string(format) + " columns, got " +
                     std::to_string(f.size()));
        Pose3 T = Pose3::Identity();
        if (format == TrajectoryFormat::Kitti) {
            double v[12];
            for (int k = 0; k < 12; ++k)
                v[k] = parse_double(f[k], name, number);
            T.matrix().topRows<3>() << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10],
                v[11];
            const double orth = (T.linear().transpose() * T.linear() - Eigen::Matrix3d::Identity()).norm();
            if (!(orth <= 1e-2)) // also NaN: huge entries overflow R^T R
                fail(name, number,
                     "the 3x3 part is not a rotation (|R^T R - I| = " + std::to_string(orth) + ")");
        } else {
            double v[7];
            for (int k = 0; k < 7; ++k)
                v[k] = parse_double(f[k + 1], name, number);
            const Eigen::Quaterniond q =
                format == TrajectoryFormat::Tum
                    ? checked_quaternion(v[6], v[3], v[4], v[5], name, number, options)
                    : checked_quaternion(v[3], v[4], v[5], v[6], name, number, options);
            T = make_pose({v[0], v[1], v[2]}, q);
            Int128 scaled = 0;
            try {
                scaled = parse_scaled_wide(f[0]);
            } catch (const std::invalid_argument& e) {
                fail(name, number, std::string("timestamp: ") + e.what());
            }
            const Int128 kGiga = 1'000'000'000;
            if (stamps_in_ns < 0) stamps_in_ns = scaled >= Int128(10'000'000'000'000) * kGiga ? 1 : 0;
            if (stamps_in_ns == 1) scaled = (scaled + (scaled >= 0 ? kGiga / 2 : -kGiga / 2)) / kGiga;
            if (scaled > Int128(INT64_MAX) || scaled < -Int128(INT64_MAX))
                fail(name, number, "timestamp out of range");
            const std::int64_t ns = static_cast<std::int64_t>(scaled);
            if (!traj.stamps_ns.empty()) {
                if (ns == traj.stamps_ns.back()) { // kept: the first pose at a stamp (as evo's nearest match)
                    if (options.warnings)
                        options.warnings->push_back(name + ":" + std::to_string(number) +
                                                    ": duplicate timestamp (same as line " +
                                                    std::to_string(previous_line) + "): pose dropped");
                    return;
                }
                if (ns < traj.stamps_ns.back())
                    fail(name, number,
                         "timestamp earlier than on line " + std::to_string(previous_line) + " (unsorted)");
            }
            traj.stamps_ns.push_back(ns);
        }
        traj.poses.push_back(T);
        traj.lines.push_back(number);
        previous_line = number;
    });
    if (traj.empty()) throw TrajectoryError(name + ": no poses in the file");
    return traj;
}

Trajectory read_trajectory(const std::string& path, const ReadOptions& options) {
    Trajectory traj = parse_trajectory(read_text(path), path, options);
    if (!options.times_path.empty()) {
        if (traj.has_stamps())
            throw TrajectoryError(path +
                                  ": has its own timestamps; a times file applies only to KITTI files");
        traj.stamps_ns = read_times(options.times_path);
        if (traj.stamps_ns.size() != traj.size())
            throw TrajectoryError(options.times_path + ": " + std::to_string(traj.stamps_ns.size()) +
                                  " times for " + std::to_string(traj.size()) + " poses in " + path);
        for (std::size_t i = 1; i < traj.stamps_ns.size(); ++i)
            if (traj.stamps_ns[i] <= traj.stamps_ns[i - 1])
                throw TrajectoryError(options.times_path + ":" + std::to_string(i + 1) +
                                      ": time not after the previous one");
    }
    return traj;
}

} // namespace slamfuse::geometry
