#pragma once
// A fuzz input as a file that the parsers open by name, as the tools do: a memory file (memfd), named
// /proc/self/fd/N. Nothing touches the disk, and each input costs one small write.
#include <cstddef>
#include <cstdint>
#include <string>
#include <sys/mman.h>
#include <unistd.h>

namespace slamfuse::fuzzing {

class MemoryFile {
  public:
    MemoryFile(const std::uint8_t* data, std::size_t size) : fd_(::memfd_create("fuzz", 0)) {
        if (fd_ >= 0 && size > 0 && ::write(fd_, data, size) != static_cast<ssize_t>(size)) {
            ::close(fd_);
            fd_ = -1;
        }
        if (fd_ >= 0) ::lseek(fd_, 0, SEEK_SET);
        path_ = "/proc/self/fd/" + std::to_string(fd_);
    }
    explicit MemoryFile(const std::string& text)
        : MemoryFile(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()) {}
    ~MemoryFile() {
        if (fd_ >= 0) ::close(fd_);
    }
    MemoryFile(const MemoryFile&) = delete;
    MemoryFile& operator=(const MemoryFile&) = delete;

    bool ok() const { return fd_ >= 0; }
    int fd() const { return fd_; }
    const std::string& path() const { return path_; }

  private:
    int fd_;
    std::string path_;
};

} // namespace slamfuse::fuzzing
