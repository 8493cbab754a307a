#pragma once
// Reading slam-run's output in tests.
#include "stream/records.hpp"
#include "support.hpp"

#include <string>
#include <vector>

namespace slamfuse::test {

struct Rec {
    stream::RecordHeader header;
    std::vector<std::byte> payload;
    stream::RecordType type() const { return static_cast<stream::RecordType>(header.type); }
    template <class T> T as() const;
};

struct Output {
    std::vector<Rec> records;
    bool complete = false;
    std::string error;
    std::vector<const Rec*> of(stream::RecordType type) const;
};

/// Every record of the stream file at `path` (complete = it ended with its end record).
Output read_output(const std::string& path);

/// A sample stream of `frames` frames written to a file in a fresh folder; returns its path.
std::string sample_file(std::uint32_t frames, std::uint32_t width = 16, std::uint32_t height = 8);

} // namespace slamfuse::test
