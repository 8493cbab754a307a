#pragma once
// The stand-in's ROS_BREAK / ROS_ASSERT: where ROS aborts the process, the stand-in throws
// ros::standin::Fault, which ends the node's thread and is reported to the driver (ros/standin.h).
#include "ros/standin.h"

#define ROS_BREAK() ::ros::standin::fail(__FILE__, __LINE__, "ROS_BREAK()")
#define ROS_ASSERT(cond)                                                                                     \
    do {                                                                                                     \
        if (!(cond)) ::ros::standin::fail(__FILE__, __LINE__, "ROS_ASSERT(" #cond ") failed");               \
    } while (false)
#define ROS_ASSERT_MSG(cond, ...)                                                                            \
    do {                                                                                                     \
        if (!(cond)) ::ros::standin::fail(__FILE__, __LINE__, "ROS_ASSERT(" #cond ") failed");               \
    } while (false)
