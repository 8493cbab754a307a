#pragma once
// The stand-in's tf::TransformBroadcaster: accepts transforms and sends them nowhere (there is no tf
// listener in process; a driver reads poses from the nodes' topics). Debian's tf/transform_datatypes.h
// gives tf::StampedTransform.
#include <tf/transform_datatypes.h>

#include <vector>

namespace tf {

class TransformBroadcaster {
  public:
    TransformBroadcaster() = default;
    void sendTransform(const StampedTransform& /*transform*/) {}
    void sendTransform(const std::vector<StampedTransform>& /*transforms*/) {}
};

} // namespace tf
