#pragma once
// The stand-in's ros::Rate (in place of rostime's): a node's loop `while (ros::ok()) { ros::spinOnce();
// ...; rate.sleep(); }` is driven by its messages, not by the clock: sleep() returns once a message waits
// for the calling thread's node (or at shutdown), so a driver that publishes one scan and waits for its
// result runs the loop in lock step, with no polling. The frequency is kept but not used.
#include "ros/standin.h"

namespace ros {

class Rate {
  public:
    explicit Rate(double frequency) : frequency_(frequency) {}
    bool sleep() {
        standin::wait_for_message();
        return true;
    }
    double frequency() const { return frequency_; }

  private:
    double frequency_;
};

} // namespace ros
