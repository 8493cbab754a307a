#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace slamfuse::stream {

/// A stream that cannot be read further: bad magic or version, corrupt header or payload,
/// truncation, an unknown critical record, an order violation. Tools exit with code 3.
class StreamError : public std::runtime_error {
  public:
    StreamError(const std::string& what, std::uint64_t offset)
        : std::runtime_error(what + " (at byte " + std::to_string(offset) + ")"), offset_(offset) {}
    /// Byte offset in the stream where the fault was found.
    std::uint64_t offset() const { return offset_; }

  private:
    std::uint64_t offset_;
};

/// The reader of our output went away (EPIPE). Tools end quietly.
class BrokenPipe : public std::runtime_error {
  public:
    BrokenPipe() : std::runtime_error("broken pipe") {}
};

} // namespace slamfuse::stream
