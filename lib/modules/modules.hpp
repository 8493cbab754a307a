#pragma once
// Optional modules: the heavy readers (ROS bags, image files, image metrics, ...) live in shared modules
// that a tool loads on first use, so a tool that never needs them never loads their libraries. A module
// `NAME` is the file `slamfuse-NAME.so` in the module folder; it exports one C symbol,
// `slamfuse_module`, returning the address of its table (a struct of function pointers the caller and the
// module share through a header). Modules are loaded once and never unloaded.
#include <stdexcept>
#include <string>

namespace slamfuse::modules {

/// A module that cannot be found or loaded: the message names the file and the loader's reason.
class ModuleError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The folder modules are loaded from: $SLAMFUSE_MODULE_DIR, else `lib/slamfuse` beside the running
/// program's folder (bin/../lib/slamfuse, installed or in the build tree), else the build tree's.
std::string folder();

/// The table module `name` exports (loaded on the first call; thread-safe). Throws ModuleError.
const void* table(const std::string& name);

/// table(name) as the module's table type.
template <class Table> const Table& get(const std::string& name) {
    return *static_cast<const Table*>(table(name));
}

} // namespace slamfuse::modules

/// In a module's one registration .cpp: SLAMFUSE_MODULE(table) exports `table` (a static object).
#define SLAMFUSE_MODULE(table)                                                                               \
    extern "C" __attribute__((visibility("default"))) const void* slamfuse_module() {                        \
        return &(table);                                                                                     \
    }
