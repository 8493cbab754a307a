#pragma once
// The boundary between Bag and the ROS libraries: the module slamfuse-rosbag.so (bag.cpp) implements
// Reader, and Bag (open.cpp) forwards to it, so that only a program that opens a bag loads ROS.
#include "bag/bag.hpp"

namespace slamfuse::bag {

/// Bag's queries, as bag.hpp documents them.
class Reader {
  public:
    virtual ~Reader() = default;
    virtual std::vector<TopicInfo> topics() const = 0;
    virtual TopicInfo topic(const std::string& name) const = 0;
    virtual std::vector<std::int64_t> stamps(const std::string& topic) const = 0;
    virtual std::vector<PoseSample> poses(const std::string& topic) const = 0;
    virtual CloudMessage cloud(const std::string& topic, std::size_t i) const = 0;
    virtual ImageMessage image(const std::string& topic, std::size_t i) const = 0;
    virtual std::optional<CompressedImageMessage> compressed_image(const std::string& topic,
                                                                   std::size_t i) const = 0;
    virtual ImuMessage imu(const std::string& topic, std::size_t i) const = 0;
    virtual CameraInfoMessage camera_info(const std::string& topic, std::size_t i) const = 0;
    virtual std::string frame_id(const std::string& topic, std::size_t i) const = 0;
};

/// The table of module "rosbag": opens and indexes a bag (BagError as Bag's constructor).
struct ReaderModule {
    std::unique_ptr<Reader> (*open)(const std::string& path);
};

} // namespace slamfuse::bag
