#pragma once
// The stand-in's <ros/ros.h> (README.md beside include/): the node API a ROS 1 node's main uses, in
// process and without a master. Debian's time and message headers are used as they are.
//   ros::init, ros::ok, ros::spin, ros::spinOnce, ros::shutdown, ros::Rate (ros/rate.h)
//   ros::NodeHandle: param (read and default), getParam, hasParam, subscribe (a free function or a member
//     function taking the message's ConstPtr), advertise
//   ros::Publisher: publish (the message copied once and shared), getNumSubscribers, getTopic
//   console macros (ros/console.h), ROS_BREAK / ROS_ASSERT (ros/assert.h)
// A private NodeHandle ("~") takes absolute names only (LeGO-LOAM's nodes use one so): a relative name on it
// would resolve under the node's name, and is a Fault.
// Not here (a node using them does not compile): services, timers, namespaced node handles,
// remapping, latching, subscriber callbacks of other signatures, setParam, Time::now() under simulated
// time. A Subscriber is only a handle: dropping it does not unsubscribe.
#include "ros/assert.h"
#include "ros/console.h"
#include "ros/rate.h"
#include "ros/standin.h"

#include <ros/duration.h>
#include <ros/message_event.h> // ros::DefaultMessageCreator, which pcl_conversions specialises
#include <ros/static_assert.h> // ROS_STATIC_ASSERT, used by pcl_conversions
#include <ros/time.h>

#include <boost/make_shared.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <type_traits>
#include <typeindex>

namespace ros {

namespace init_options {
enum InitOption { NoSigintHandler = 1, AnonymousName = 2, NoRosout = 4 };
}

/// Binds the calling thread to a new node called `name` (argc, argv and options are not read).
inline void init(int& /*argc*/, char** /*argv*/, const std::string& name, std::uint32_t /*options*/ = 0) {
    standin::init_node(name);
}
inline bool ok() {
    return standin::ok();
}
inline void shutdown() {
    standin::shutdown();
}
/// Runs the calling thread's node's callbacks as they come, until shutdown.
inline void spin() {
    while (standin::ok()) {
        standin::wait_for_message();
        standin::spin_once();
    }
}
inline void spinOnce() {
    standin::spin_once();
}

class Publisher {
  public:
    Publisher() = default;
    Publisher(std::string topic, std::type_index type) : topic_(std::move(topic)), type_(type) {}
    template <class M> void publish(const M& message) const {
        if (topic_.empty()) throw standin::Fault("publish on a Publisher never advertised");
        if (std::type_index(typeid(M)) != type_)
            throw standin::Fault("publish on " + topic_ + " of another type than advertised");
        if (standin::subscribers(topic_) == 0) return; // as ROS: nothing is serialised for nobody
        standin::publish(topic_, typeid(M), boost::make_shared<const M>(message));
    }
    template <class M> void publish(const boost::shared_ptr<M>& message) const { publish(*message); }
    std::uint32_t getNumSubscribers() const {
        return topic_.empty() ? 0 : static_cast<std::uint32_t>(standin::subscribers(topic_));
    }
    const std::string& getTopic() const { return topic_; }

  private:
    std::string topic_;
    std::type_index type_ = typeid(void);
};

class Subscriber {
  public:
    Subscriber() = default;
    explicit Subscriber(std::string topic) : topic_(std::move(topic)) {}
    const std::string& getTopic() const { return topic_; }

  private:
    std::string topic_;
};

class NodeHandle {
  public:
    /// The global namespace, or the private one ("~") with absolute names only: a named handle, or a
    /// relative name on a private one, would resolve under another namespace.
    explicit NodeHandle(const std::string& ns = std::string()) : private_(ns == "~") {
        if (!ns.empty() && ns != "/" && ns != "~")
            throw standin::Fault(standin::node_name() + ": NodeHandle(\"" + ns +
                                 "\"): the ROS stand-in has only the global namespace (and \"~\" with "
                                 "absolute names)");
        standin::node_name(); // a NodeHandle before ros::init is a Fault, as in ROS
    }

    template <class T> bool getParam(const std::string& name, T& value) const {
        std::string text;
        bool is_number = false;
        if (!standin::get_param(global(name), text, is_number)) return false;
        if constexpr (std::is_same_v<T, std::string>) {
            value = text;
        } else if constexpr (std::is_same_v<T, bool>) {
            if (text != "true" && text != "false") wrong_type(name, text, "a bool");
            value = text == "true";
        } else {
            static_assert(std::is_arithmetic_v<T>,
                          "the ROS stand-in has numeric, bool and string parameters");
            if (!is_number) wrong_type(name, text, "a number");
            const double number = std::stod(text);
            if constexpr (std::is_integral_v<T>)
                if (number != std::floor(number)) wrong_type(name, text, "an integer");
            value = static_cast<T>(number);
        }
        return true;
    }
    bool hasParam(const std::string& name) const {
        std::string text;
        bool is_number = false;
        return standin::get_param(global(name), text, is_number);
    }
    template <class T> bool param(const std::string& name, T& value, const T& fallback) const {
        if (getParam(name, value)) return true;
        value = fallback;
        return false;
    }
    template <class T> T param(const std::string& name, const T& fallback) const {
        T value;
        param(name, value, fallback);
        return value;
    }

    template <class M>
    Subscriber subscribe(const std::string& topic, std::uint32_t queue_size,
                         void (*callback)(const boost::shared_ptr<const M>&)) const {
        absolute_if_private(topic);
        standin::subscribe(topic, typeid(M), queue_size, [callback](const standin::Message& message) {
            callback(boost::static_pointer_cast<const M>(message));
        });
        return Subscriber(topic);
    }
    template <class M, class C>
    Subscriber subscribe(const std::string& topic, std::uint32_t queue_size,
                         void (C::*callback)(const boost::shared_ptr<const M>&), C* object) const {
        absolute_if_private(topic);
        standin::subscribe(topic, typeid(M), queue_size, [callback, object](const standin::Message& message) {
            (object->*callback)(boost::static_pointer_cast<const M>(message));
        });
        return Subscriber(topic);
    }

    template <class M> Publisher advertise(const std::string& topic, std::uint32_t /*queue_size*/) const {
        absolute_if_private(topic);
        standin::advertise(topic, typeid(M));
        return Publisher(topic, typeid(M));
    }

  private:
    std::string global(const std::string& name) const {
        absolute_if_private(name);
        return !name.empty() && name[0] == '/' ? name.substr(1) : name;
    }
    void absolute_if_private(const std::string& name) const {
        if (private_ && (name.empty() || name[0] != '/'))
            throw standin::Fault(
                standin::node_name() + ": the relative name '" + name +
                "' on a private NodeHandle (\"~\"): the ROS stand-in takes absolute names there");
    }

    bool private_ = false;
    [[noreturn]] static void wrong_type(const std::string& name, const std::string& text,
                                        const char* wanted) {
        throw standin::Fault(standin::node_name() + ": parameter " + name + " is '" + text + "', not " +
                             wanted);
    }
};

} // namespace ros
