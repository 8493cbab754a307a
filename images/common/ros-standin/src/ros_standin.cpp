// The ROS stand-in's state (include/ros/standin.h): topics, nodes with their callback queues, parameters
// and the first fault. One mutex guards it all ("the progress lock"); a node's callbacks run outside it.
#include "ros/console.h"
#include "ros/standin.h"

#include <condition_variable>
#include <cstdarg>
#include <cstdio>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

namespace ros::standin {

namespace {

struct Node;

struct Subscription {
    Node* node = nullptr; // null: a driver's listen(), delivered in the publishing thread
    std::type_index type = typeid(void);
    std::size_t queue_size = 0;
    std::size_t waiting = 0; // messages queued for the node and not yet delivered
    Delivery deliver;
};

struct Pending {
    Subscription* subscription;
    Message message;
};

struct Node {
    std::string name;
    std::deque<Pending> queue;
    bool ready = false;
    bool waiting = false; // in wait_for_message (wait_until_idle)
};

struct Topic {
    std::type_index type = typeid(void); // of the first advertise or subscribe
    std::vector<std::unique_ptr<Subscription>> subscriptions;
};

struct Param {
    std::string text;
    bool is_number = false;
};

struct State {
    std::mutex mutex;
    std::condition_variable changed; // a delivery, a node's state, a fault, shutdown
    std::map<std::string, Topic> topics;
    std::vector<std::unique_ptr<Node>> nodes;
    std::map<std::string, Param> params;
    std::string fault;
    bool shut_down = false;
};

State& state() {
    static State* s = new State; // never destroyed: node threads wait on it until the process ends
    return *s;
}

thread_local Node* this_node = nullptr;

Node& require_node() {
    if (!this_node) throw Fault("a ROS call outside a node's thread (no ros::init in it)");
    return *this_node;
}

Topic& topic_of(State& s, const std::string& name, std::type_index type) {
    Topic& topic = s.topics[name];
    if (topic.type == typeid(void)) topic.type = type;
    if (topic.type != type) throw Fault("topic " + name + " used with two message types");
    return topic;
}

} // namespace

void init_node(const std::string& name) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    if (this_node) throw Fault("ros::init(" + name + ") in the thread of node " + this_node->name);
    s.nodes.push_back(std::make_unique<Node>());
    s.nodes.back()->name = name;
    this_node = s.nodes.back().get();
}

const std::string& node_name() {
    return require_node().name;
}

void subscribe(const std::string& topic, std::type_index type, std::size_t queue_size, Delivery deliver) {
    Node& node = require_node();
    State& s = state();
    std::lock_guard lock(s.mutex);
    auto subscription = std::make_unique<Subscription>();
    subscription->node = &node;
    subscription->type = type;
    subscription->queue_size = queue_size;
    subscription->deliver = std::move(deliver);
    topic_of(s, topic, type).subscriptions.push_back(std::move(subscription));
}

void listen(const std::string& topic, std::type_index type, Delivery deliver) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    auto subscription = std::make_unique<Subscription>();
    subscription->type = type;
    subscription->deliver = std::move(deliver);
    topic_of(s, topic, type).subscriptions.push_back(std::move(subscription));
}

void advertise(const std::string& topic, std::type_index type) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    topic_of(s, topic, type);
}

void publish(const std::string& name, std::type_index type, const Message& message) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    Topic& topic = topic_of(s, name, type);
    for (const auto& subscription : topic.subscriptions) {
        if (!subscription->node) {
            subscription->deliver(message);
            continue;
        }
        // ROS would drop the oldest message here; a driver in lock step never lets it happen.
        if (subscription->waiting == subscription->queue_size)
            throw Fault(name + ": more than " + std::to_string(subscription->queue_size) +
                        " messages wait for node " + subscription->node->name + " (ROS would drop one)");
        ++subscription->waiting;
        subscription->node->queue.push_back({subscription.get(), message});
    }
    s.changed.notify_all();
}

std::size_t subscribers(const std::string& name) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    const auto topic = s.topics.find(name);
    return topic == s.topics.end() ? 0 : topic->second.subscriptions.size();
}

void spin_once() {
    Node& node = require_node();
    State& s = state();
    std::deque<Pending> due;
    {
        std::lock_guard lock(s.mutex);
        if (!node.ready) {
            node.ready = true;
            s.changed.notify_all();
        }
        due.swap(node.queue);
        for (const Pending& p : due)
            --p.subscription->waiting;
    }
    for (const Pending& p : due)
        p.subscription->deliver(p.message);
}

void wait_for_message() {
    Node& node = require_node();
    State& s = state();
    std::unique_lock lock(s.mutex);
    node.ready = true;
    node.waiting = true;
    s.changed.notify_all(); // ready, and perhaps the last node to go idle
    s.changed.wait(lock, [&] { return !node.queue.empty() || s.shut_down; });
    node.waiting = false;
}

bool ok() {
    State& s = state();
    std::lock_guard lock(s.mutex);
    return !s.shut_down;
}

void shutdown() {
    State& s = state();
    std::lock_guard lock(s.mutex);
    s.shut_down = true;
    s.changed.notify_all();
}

void set_param(const std::string& name, const std::string& value) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    s.params[name] = {value, false};
}

void set_param(const std::string& name, double value) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    State& s = state();
    std::lock_guard lock(s.mutex);
    s.params[name] = {text.str(), true};
}

bool get_param(const std::string& name, std::string& text, bool& is_number) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    const auto param = s.params.find(name);
    if (param == s.params.end()) return false;
    text = param->second.text;
    is_number = param->second.is_number;
    return true;
}

void start_node(const std::string& name, int (*main)(int, char**)) {
    std::thread([name, main] {
        std::string fault;
        try {
            std::string program = name;
            char* argv[] = {program.data(), nullptr};
            const int code = main(1, argv);
            fault = name + ": its main returned " + std::to_string(code) +
                    " (a node runs until the process ends)";
        } catch (const std::exception& e) {
            fault = e.what();
        } catch (...) {
            fault = name + ": an exception that is not a std::exception";
        }
        State& s = state();
        std::lock_guard lock(s.mutex);
        if (s.fault.empty()) s.fault = fault;
        s.changed.notify_all();
    }).detach();
}

std::string wait_until(const std::function<bool()>& done) {
    State& s = state();
    std::unique_lock lock(s.mutex);
    s.changed.wait(lock, [&] { return !s.fault.empty() || done(); });
    return s.fault;
}

std::string wait_until_idle() {
    State& s = state();
    std::unique_lock lock(s.mutex);
    s.changed.wait(lock, [&] {
        if (!s.fault.empty()) return true;
        for (const auto& node : s.nodes)
            if (!node->waiting || !node->queue.empty()) return false;
        return true;
    });
    return s.fault;
}

std::string wait_for_nodes(std::size_t count) {
    State& s = state();
    std::unique_lock lock(s.mutex);
    s.changed.wait(lock, [&] {
        std::size_t ready = 0;
        for (const auto& node : s.nodes)
            ready += node->ready;
        return !s.fault.empty() || ready >= count;
    });
    return s.fault;
}

void fail(const char* file, int line, const std::string& what) {
    const std::string node = this_node ? this_node->name : std::string("a thread without a node");
    throw Fault(node + ": " + what + " at " + file + ":" + std::to_string(line));
}

void log_text(Level level, const std::string& text) {
    if (level == Level::Debug) return;
    static const char* const names[] = {"DEBUG", " INFO", " WARN", "ERROR", "FATAL"};
    std::fprintf(stderr, "[%s] %s: %s\n", names[static_cast<int>(level)],
                 this_node ? this_node->name.c_str() : "ros", text.c_str());
}

void log(Level level, const char* format, ...) {
    if (level == Level::Debug) return;
    char text[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    log_text(level, text);
}

} // namespace ros::standin
