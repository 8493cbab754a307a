#pragma once
// The stand-in's rosconsole: ROS_{DEBUG,INFO,WARN,ERROR,FATAL}(printf format, ...) and their _STREAM
// forms. Lines go to stderr as "[ WARN] node: text"; DEBUG is compiled in but not printed (rosconsole's
// default level is INFO). No named loggers, throttling or configuration files.
#include <sstream>
#include <string>

namespace ros::standin {
enum class Level { Debug, Info, Warn, Error, Fatal };
void log(Level level, const char* format, ...) __attribute__((format(printf, 2, 3)));
void log_text(Level level, const std::string& text);
} // namespace ros::standin

#define ROS_STANDIN_LOG(level, ...) ::ros::standin::log(::ros::standin::Level::level, __VA_ARGS__)
#define ROS_STANDIN_LOG_STREAM(level, args)                                                                  \
    do {                                                                                                     \
        std::ostringstream ros_standin_text;                                                                 \
        ros_standin_text << args;                                                                            \
        ::ros::standin::log_text(::ros::standin::Level::level, ros_standin_text.str());                      \
    } while (false)
#define ROS_DEBUG(...) ROS_STANDIN_LOG(Debug, __VA_ARGS__)
#define ROS_INFO(...) ROS_STANDIN_LOG(Info, __VA_ARGS__)
#define ROS_WARN(...) ROS_STANDIN_LOG(Warn, __VA_ARGS__)
#define ROS_ERROR(...) ROS_STANDIN_LOG(Error, __VA_ARGS__)
#define ROS_FATAL(...) ROS_STANDIN_LOG(Fatal, __VA_ARGS__)
#define ROS_DEBUG_STREAM(args) ROS_STANDIN_LOG_STREAM(Debug, args)
#define ROS_INFO_STREAM(args) ROS_STANDIN_LOG_STREAM(Info, args)
#define ROS_WARN_STREAM(args) ROS_STANDIN_LOG_STREAM(Warn, args)
#define ROS_ERROR_STREAM(args) ROS_STANDIN_LOG_STREAM(Error, args)
#define ROS_FATAL_STREAM(args) ROS_STANDIN_LOG_STREAM(Fatal, args)
