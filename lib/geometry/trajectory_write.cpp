#include "geometry/trajectory_io.hpp"
#include "stream/output_file.hpp"

#include <charconv>
#include <cstdlib>
#include <ostream>
#include <sstream>
#include <system_error>

namespace slamfuse::geometry {

namespace {

/// The shortest text that reads back to the same double.
void put(std::ostream& out, double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.write(buf, r.ptr - buf);
}

void require_stamps(const Trajectory& t, const char* format) {
    if (!t.has_stamps())
        throw TrajectoryError(std::string(format) + " needs timestamps; the trajectory has none");
}

} // namespace

std::string format_seconds(std::int64_t ns) {
    const bool negative = ns < 0;
    const std::uint64_t a = negative ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
    std::string frac = std::to_string(a % 1'000'000'000);
    frac.insert(0, 9 - frac.size(), '0');
    std::string text = negative ? "-" : "";
    text += std::to_string(a / 1'000'000'000);
    text += '.';
    return text += frac;
}

void write_tum(std::ostream& out, const Trajectory& t) {
    require_stamps(t, "TUM");
    out << "# timestamp tx ty tz qx qy qz qw\n";
    for (std::size_t i = 0; i < t.size(); ++i) {
        const stream::Pose p = to_stream(t.poses[i]);
        out << format_seconds(t.stamps_ns[i]);
        for (double v : p.t)
            out << ' ', put(out, v);
        for (double v : p.q)
            out << ' ', put(out, v);
        out << '\n';
    }
}

void write_kitti(std::ostream& out, const Trajectory& t, std::ostream* times) {
    for (std::size_t i = 0; i < t.size(); ++i) {
        const auto& m = t.poses[i].matrix();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
                if (r || c) out << ' ';
                put(out, m(r, c));
            }
        out << '\n';
        if (times && t.has_stamps()) *times << format_seconds(t.stamps_ns[i]) << '\n';
    }
}

void write_euroc(std::ostream& out, const Trajectory& t) {
    require_stamps(t, "EuRoC");
    out << "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n";
    for (std::size_t i = 0; i < t.size(); ++i) {
        const stream::Pose p = to_stream(t.poses[i]);
        out << t.stamps_ns[i];
        for (double v : p.t)
            out << ',', put(out, v);
        for (double v : {p.q[3], p.q[0], p.q[1], p.q[2]})
            out << ',', put(out, v);
        out << '\n';
    }
}

void write_trajectory(const std::string& path, const Trajectory& t, TrajectoryFormat format,
                      const std::string& times_path) {
    std::ostringstream out, times;
    switch (format) {
    case TrajectoryFormat::Tum:
        write_tum(out, t);
        break;
    case TrajectoryFormat::Euroc:
        write_euroc(out, t);
        break;
    case TrajectoryFormat::Kitti:
        write_kitti(out, t, times_path.empty() ? nullptr : &times);
        break;
    case TrajectoryFormat::Auto:
        throw TrajectoryError("write_trajectory: name a format");
    }
    try { // each file appears only when complete, the times first
        if (!times_path.empty()) stream::write_file(times_path, times.str());
        stream::write_file(path, out.str());
    } catch (const std::system_error& e) {
        throw TrajectoryError(e.what());
    }
}

} // namespace slamfuse::geometry
