#include "stream/output_file.hpp"

#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace slamfuse::stream {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int error) {
    throw std::system_error(error, std::generic_category(), what + " " + path);
}

std::string folder_of(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

std::string temporary_beside(const std::string& path) {
    const auto slash = path.rfind('/');
    const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    char suffix[40];
    std::snprintf(suffix, sizeof suffix, ".tmp-%ld-%08x", static_cast<long>(::getpid()),
                  static_cast<unsigned>(std::random_device{}()));
    return folder + "." + name + suffix;
}

} // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    // A target that exists and is not a regular file (/dev/null, a FIFO, /dev/stdout) is written in place:
    // a rename over it would replace the device or pipe with a file.
    if (struct stat st; ::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd_ < 0) fail("cannot open", path_, errno);
        return;
    }
    for (int attempt = 0; fd_ < 0; ++attempt) {
        temporary_ = temporary_beside(path_);
        fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
        if (fd_ < 0 && (errno != EEXIST || attempt == 8)) fail("cannot create", path_, errno);
    }
}

OutputFile::~OutputFile() {
    discard();
    if (fd_ >= 0) ::close(fd_);
}

void OutputFile::commit() {
    if (committed_) return;
    if (temporary_.empty()) { // written in place
        committed_ = true;
        return;
    }
    if (::fsync(fd_) != 0 && errno != EINVAL) fail("cannot write", path_, errno);
    if (::rename(temporary_.c_str(), path_.c_str()) != 0)
        fail("cannot rename the temporary to", path_, errno);
    committed_ = true;
    // The rename itself reaches the disk with the folder (a failure here loses nothing already written).
    if (const int dir = ::open(folder_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
}

void OutputFile::discard() noexcept {
    if (committed_ || temporary_.empty()) return;
    ::unlink(temporary_.c_str());
    temporary_.clear();
}

void write_file(const std::string& path, std::string_view bytes) {
    OutputFile file(path);
    for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(file.fd(), bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail("cannot write", path, errno);
        done += static_cast<std::size_t>(n);
    }
    file.commit();
}

} // namespace slamfuse::stream
