#pragma once
// The boundary to OpenCV for thumbnails: the module slamfuse-thumbnails.so (thumbnail_image.cpp) encodes
// them, loaded by encode_thumbnail() (thumbnails.cpp) on the first image.
#include "stream/records.hpp"

#include <vector>

namespace slamfuse::diagnose {

/// The table of module "thumbnails": encode_thumbnail as thumbnails.hpp documents it.
struct ThumbnailModule {
    std::vector<unsigned char> (*encode)(const stream::Image& image, int max_width);
};

} // namespace slamfuse::diagnose
