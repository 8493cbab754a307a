#include "bag/reader.hpp"
#include "modules/modules.hpp"

namespace slamfuse::bag {

Bag::Bag(const std::string& path) : path_(path) {
    const ReaderModule* module = nullptr;
    try {
        module = &modules::get<ReaderModule>("rosbag");
    } catch (const modules::ModuleError& e) {
        throw BagError(path + ": " + e.what());
    }
    reader_ = module->open(path);
}

Bag::~Bag() = default;
Bag::Bag(Bag&&) noexcept = default;
Bag& Bag::operator=(Bag&&) noexcept = default;

const std::string& Bag::path() const {
    return path_;
}
std::vector<TopicInfo> Bag::topics() const {
    return reader_->topics();
}
TopicInfo Bag::topic(const std::string& name) const {
    return reader_->topic(name);
}
std::vector<std::int64_t> Bag::stamps(const std::string& topic) const {
    return reader_->stamps(topic);
}
std::vector<PoseSample> Bag::poses(const std::string& topic) const {
    return reader_->poses(topic);
}
CloudMessage Bag::cloud(const std::string& topic, std::size_t i) const {
    return reader_->cloud(topic, i);
}
ImageMessage Bag::image(const std::string& topic, std::size_t i) const {
    return reader_->image(topic, i);
}
std::optional<CompressedImageMessage> Bag::compressed_image(const std::string& topic, std::size_t i) const {
    return reader_->compressed_image(topic, i);
}
ImuMessage Bag::imu(const std::string& topic, std::size_t i) const {
    return reader_->imu(topic, i);
}
CameraInfoMessage Bag::camera_info(const std::string& topic, std::size_t i) const {
    return reader_->camera_info(topic, i);
}
std::string Bag::frame_id(const std::string& topic, std::size_t i) const {
    return reader_->frame_id(topic, i);
}

} // namespace slamfuse::bag
