#include "datasets/common/files.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace slamfuse::datasets {

bool is_file(const std::string& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}
bool is_dir(const std::string& path) {
    std::error_code ec;
    return fs::is_directory(path, ec);
}
void require_file(const std::string& path, const std::string& what) {
    if (!is_file(path)) throw DatasetError(path + ": missing " + what);
}
void require_dir(const std::string& path, const std::string& what) {
    if (!is_dir(path)) throw DatasetError(path + ": missing " + what + " folder");
}

std::vector<std::byte> read_bytes(const std::string& path, const std::string& what) {
    require_file(path, what);
    std::ifstream in(path, std::ios::binary);
    std::vector<std::byte> bytes(fs::file_size(path));
    if (!in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size())))
        throw DatasetError(path + ": cannot read the " + what);
    return bytes;
}

std::vector<std::string> list_files(const std::string& dir, const std::string& ext) {
    require_dir(dir, "data");
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.size() > ext.size() && name.ends_with(ext))
            out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string join(const std::string& a, const std::string& b) {
    if (a.empty()) return b;
    return a.back() == '/' ? a + b : a + "/" + b;
}

std::string folder_name(const std::string& path) {
    const fs::path p = fs::path(path).lexically_normal();
    return p.filename().empty() ? p.parent_path().filename().string() : p.filename().string();
}

} // namespace slamfuse::datasets
