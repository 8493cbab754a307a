#include "datasets/readers/kitti/sequence.hpp"

#include "datasets/common/errors.hpp"

namespace slamfuse::datasets {

void require_count(std::size_t have, std::size_t want, const std::string& path, const std::string& what) {
    if (have != want)
        throw DatasetError(path + ": " + std::to_string(have) + " " + what + ", expected " +
                           std::to_string(want) + " (one per frame)");
}

void FrameCount::agree(std::size_t n, const std::string& path, const std::string& what) {
    if (known_) return require_count(n, n_, path, what);
    known_ = true;
    n_ = n;
}

} // namespace slamfuse::datasets
