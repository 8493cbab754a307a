#include "run/shm_place.hpp"

#include "errors/errors.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace slamfuse::run {

ShmPlace parse_shm_place(const std::string& text) {
    const auto colon = text.find(':');
    ShmPlace place{text.substr(0, colon), colon == std::string::npos ? "" : text.substr(colon + 1)};
    if (place.host_dir.empty() || place.host_dir[0] != '/' ||
        (colon != std::string::npos && (place.adapter_dir.empty() || place.adapter_dir[0] != '/')))
        throw UsageError("--shm-dir: expected HOST_DIR[:ADAPTER_DIR], absolute paths, got '" + text + "'");
    return place;
}

std::string default_shm_dir() {
    return ::access("/dev/shm", W_OK | X_OK) == 0 ? "/dev/shm" : "";
}

TempFolder::TempFolder(const std::string& parent) {
    std::string pattern = parent + "/slamfuse-run-XXXXXX";
    if (!::mkdtemp(pattern.data()))
        throw std::runtime_error("cannot create a folder in " + parent + ": " + std::strerror(errno));
    path_ = pattern;
    ::chmod(path_.c_str(), 0755);
}

TempFolder::~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

} // namespace slamfuse::run
