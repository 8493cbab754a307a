#include "support.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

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
