#pragma once
// slamfuse's in-process stand-in for the ROS 1 node API (README.md beside include/): what a ROS node's
// main needs to run without a master, with every node of a pipeline as a thread of one process. This
// header is the stand-in's own interface, used by its ros/ros.h and by the adapter that drives the nodes;
// the state behind it lives once, in libros_standin.so (never in inline code: each node is a library of
// its own with hidden symbols, and an inline function's static would be one copy per library).
//
// Topics: a publish() hands the message (shared, const) to every subscription of the topic: a node's
// subscription gets it queued for that node's thread (run by its spin/spinOnce), a driver's listen() is
// called at once in the publishing thread. Anything this stand-in does not do throws ros::standin::Fault,
// which stops the node's thread and is reported by wait_until() to the driver.
#include <boost/shared_ptr.hpp>

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <typeindex>

namespace ros::standin {

/// Something a node did that the stand-in does not implement, or a node that failed (ROS_BREAK, an
/// exception, its main returning): the text says which node and what.
struct Fault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

using Message = boost::shared_ptr<const void>;
using Delivery = std::function<void(const Message&)>;

/// Binds the calling thread to a new node (ros::init). A thread has at most one node.
void init_node(const std::string& name);
/// The calling thread's node's name; throws Fault in a thread without a node.
const std::string& node_name();
/// A subscription of the calling thread's node: messages of `type` on `topic`, at most `queue_size`
/// waiting (more would be dropped by ROS: here they are a Fault).
void subscribe(const std::string& topic, std::type_index type, std::size_t queue_size, Delivery deliver);
/// A driver's subscription: `deliver` runs in the publishing thread, with the stand-in's progress lock
/// held (it must not publish); wait_until() predicates see what it stored.
void listen(const std::string& topic, std::type_index type, Delivery deliver);
void advertise(const std::string& topic, std::type_index type);
void publish(const std::string& topic, std::type_index type, const Message& message);
std::size_t subscribers(const std::string& topic);

/// Runs the callbacks waiting for the calling thread's node, in the order published, without waiting.
void spin_once();
/// Waits until a message waits for the calling thread's node, or shutdown. Marks the node ready: it has
/// subscribed and now waits (as does spin_once).
void wait_for_message();
bool ok();
void shutdown();

/// Parameters (the parameter server's global names, without the leading '/').
void set_param(const std::string& name, const std::string& value);
void set_param(const std::string& name, double value);
/// The value as text (a number as the shortest text that reads back as it), or false if unset.
bool get_param(const std::string& name, std::string& text, bool& is_number);

/// Runs `main(argc = 1, argv = {name})` on a thread of its own; the thread's end, by a return or an
/// exception, is a Fault (nodes run until the process ends).
void start_node(const std::string& name, int (*main)(int, char**));
/// Waits until `done()` (checked under the progress lock, after every delivery to a listen()er and every
/// change of a node's state) or a fault; returns the fault's text, empty if none.
std::string wait_until(const std::function<bool()>& done);
/// Waits until every node waits for a message with none queued for it (in spin or Rate::sleep): what the
/// driver last published has gone through the whole pipeline, whatever each node did or did not publish;
/// or a fault. Returns the fault's text, empty if none. A node that waits otherwise (polls, sleeps) is
/// never idle.
std::string wait_until_idle();
/// Waits until `count` nodes have reached their spin (or first spinOnce / Rate::sleep: they have
/// subscribed), or a fault; returns the fault's text, empty if none.
std::string wait_for_nodes(std::size_t count);

/// Throws Fault "NODE: WHAT at FILE:LINE" (ROS_BREAK, a failed ROS_ASSERT).
[[noreturn]] void fail(const char* file, int line, const std::string& what);

} // namespace ros::standin
