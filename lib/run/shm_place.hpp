#pragma once
// Where slam-run puts the shared-memory file of a run: a folder as slam-run sees it and as the adapter
// sees it (the same for --exec; for a container, a folder bind-mounted into it).
#include <string>

namespace slamfuse::run {

struct ShmPlace {
    std::string host_dir;
    std::string adapter_dir; // empty: host_dir
};

/// "HOST[:INSIDE]" (both absolute). Throws UsageError.
ShmPlace parse_shm_place(const std::string& text);

/// The folder for --exec when none is given: /dev/shm when it is a writable folder, else empty.
std::string default_shm_dir();

/// A fresh folder under `parent` (mode 0755, so a container's user can read it), removed with its
/// contents when this object ends. Throws std::runtime_error.
class TempFolder {
  public:
    explicit TempFolder(const std::string& parent);
    ~TempFolder();
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

} // namespace slamfuse::run
