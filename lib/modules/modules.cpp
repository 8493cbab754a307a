#include "modules/modules.hpp"

#include <cstdlib>
#include <dlfcn.h>
#include <map>
#include <mutex>
#include <sys/stat.h>
#include <unistd.h>

#ifndef SLAMFUSE_BUILD_MODULE_DIR
#define SLAMFUSE_BUILD_MODULE_DIR ""
#endif

namespace slamfuse::modules {

namespace {

bool is_folder(const std::string& path) {
    struct stat s {};
    return !path.empty() && ::stat(path.c_str(), &s) == 0 && S_ISDIR(s.st_mode);
}

std::string program_folder() {
    char buffer[4096];
    const ssize_t n = ::readlink("/proc/self/exe", buffer, sizeof buffer - 1);
    if (n <= 0) return "";
    const std::string path(buffer, static_cast<std::size_t>(n));
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? "." : path.substr(0, slash);
}

} // namespace

std::string folder() {
    if (const char* dir = std::getenv("SLAMFUSE_MODULE_DIR"); dir && *dir) return dir;
    const std::string beside = program_folder() + "/../lib/slamfuse";
    if (is_folder(beside)) return beside;
    return SLAMFUSE_BUILD_MODULE_DIR;
}

const void* table(const std::string& name) {
    static std::mutex mutex;
    static std::map<std::string, const void*> loaded;
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = loaded.find(name); it != loaded.end()) return it->second;
    const std::string path = folder() + "/slamfuse-" + name + ".so";
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw ModuleError("cannot load module " + name + ": " + ::dlerror());
    using Entry = const void* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, "slamfuse_module"));
    if (!entry) throw ModuleError(path + ": not a slamfuse module (no slamfuse_module symbol)");
    return loaded[name] = entry();
}

} // namespace slamfuse::modules
