#pragma once
// Output files that appear under their names only when complete.
#include <string>
#include <string_view>

namespace slamfuse::stream {

/// A file written as a hidden temporary beside its target (same folder, `.NAME.tmp-PID-RANDOM`, so that
/// the rename is atomic and a killed writer leaves nothing that looks like a result); commit() syncs it
/// to disk and renames it over the target; destroyed uncommitted, it removes the temporary. Errors throw
/// std::system_error ("cannot create PATH: ...", "cannot write PATH: ..."). A target that exists and is
/// not a regular file (a device such as /dev/null, a FIFO) is written in place, with no temporary.
class OutputFile {
  public:
    explicit OutputFile(std::string path);
    ~OutputFile(); // discard() unless committed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    int fd() const { return fd_; }
    const std::string& path() const { return path_; }
    const std::string& temporary() const { return temporary_; } // empty when written in place
    /// fsync, rename over the target, fsync of the folder; the descriptor stays open until destruction.
    void commit();
    /// Removes the temporary (safe to call twice; does nothing after commit()).
    void discard() noexcept;

  private:
    std::string path_, temporary_;
    int fd_ = -1;
    bool committed_ = false;
};

/// Writes `bytes` to `path` through an OutputFile.
void write_file(const std::string& path, std::string_view bytes);

} // namespace slamfuse::stream
