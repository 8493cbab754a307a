#include "support.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

namespace fs = std::filesystem;

namespace slamfuse::test {
namespace {

struct TempRoot {
    fs::path path;
    TempRoot() {
        std::string pattern = (fs::temp_directory_path() / "slamfuse-test-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path = pattern;
    }
    ~TempRoot() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
};

/// Where each dataset of the slices comes from (README, "Data").
std::string dataset_source(std::string_view folder) {
    static const std::pair<std::string_view, std::string_view> sources[] = {
        {"kitti/raw", "KITTI raw data, https://www.cvlibs.net/datasets/kitti/raw_data.php"},
        {"kitti/odometry", "KITTI odometry, https://www.cvlibs.net/datasets/kitti/eval_odometry.php"},
        {"tum", "TUM RGB-D, https://cvg.cit.tum.de/data/datasets/rgbd-dataset/download"},
        {"euroc", "EuRoC MAV, https://projects.asl.ethz.ch/datasets/doku.php?id=kmavvisualinertialdatasets"},
        {"uzh-fpv", "UZH-FPV drone racing, https://fpv.ifi.uzh.ch/datasets/"},
        {"estimates", "evo's test data, https://github.com/MichaelGrupp/evo/tree/master/test/data"},
        {"bags", "evo's test data, https://github.com/MichaelGrupp/evo/tree/master/test/data"},
    };
    for (const auto& [prefix, source] : sources)
        if (folder.substr(0, prefix.size()) == prefix) return std::string(source);
    return "see README, \"Data\"";
}

[[noreturn]] void skip_missing(std::string_view folder) {
    std::string line = "skipped: needs ";
    line += data_dir();
    line += '/';
    line += folder;
    line += " (";
    line += dataset_source(folder);
    line += "; set SLAM_DATA, see README \"Data\")";
    if (const char* ctest = std::getenv("SLAMFUSE_CTEST"); ctest && *ctest) {
        std::fprintf(stderr, "%s\n", line.c_str());
        std::exit(77);
    }
    throw std::runtime_error(line);
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

} // namespace

std::string temp_dir() {
    static TempRoot root;
    static int counter = 0;
    fs::path p = root.path / std::to_string(counter++);
    fs::create_directories(p);
    return p.string();
}

std::string data_dir() {
    if (const char* env = std::getenv("SLAM_DATA"); env && *env) return env;
    return (fs::path(SLAMFUSE_SOURCE_DIR) / ".." / "shared" / "data").lexically_normal().string();
}

std::string data_dir(std::string_view folder) {
    while (!folder.empty() && folder.front() == '/')
        folder.remove_prefix(1);
    std::string path = data_dir() + "/";
    path += folder;
    if (!fs::exists(path)) skip_missing(folder);
    return path;
}

void require_data(std::initializer_list<std::string_view> folders) {
    for (const std::string_view folder : folders)
        data_dir(folder);
}

std::string bin(const std::string& tool) {
    return std::string(SLAMFUSE_BIN_DIR) + "/" + tool;
}

Run sh(const std::string& command) {
    const std::string dir = temp_dir();
    const std::string out = dir + "/out", err = dir + "/err", script = dir + "/cmd.sh";
    { std::ofstream(script) << command << "\n"; }
    const std::string full = "bash '" + script + "' >'" + out + "' 2>'" + err + "' </dev/null";
    Run r;
    const int status = std::system(full.c_str());
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

std::vector<std::byte> read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::string s{std::istreambuf_iterator<char>(in), {}};
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    return {p, p + s.size()};
}

void write_file(const std::string& path, const std::vector<std::byte>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path);
}

} // namespace slamfuse::test
