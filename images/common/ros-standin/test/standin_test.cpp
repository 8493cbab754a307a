// The ROS stand-in's own checks, run when an image that uses it is built (a failure fails the build): two
// nodes in lock step (a driver publishes, a relay node's callback republishes, a counting node's Rate loop
// answers; the relay's NodeHandle private, with absolute names), a node that answers only every second input
// (the driver waits until the nodes are idle), parameters read with their types, and the faults the README
// promises.
#include <ros/ros.h>
#include <std_msgs/Float64.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace {

int failures = 0;
void expect(bool ok, const std::string& what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    failures += !ok;
}

ros::Publisher relay_out;
void relay(const std_msgs::Float64ConstPtr& in) {
    std_msgs::Float64 out;
    out.data = in->data * 2; // the relay doubles
    relay_out.publish(out);
}
std::string relative_fault; // what a relative name on the relay's private NodeHandle gave
int relay_main(int argc, char** argv) {
    ros::init(argc, argv, "relay");
    ros::NodeHandle nh("~"); // a private handle, absolute names (as LeGO-LOAM's nodes)
    try {
        nh.advertise<std_msgs::Float64>("relative", 1);
    } catch (const ros::standin::Fault& e) {
        relative_fault = e.what();
    }
    relay_out = nh.advertise<std_msgs::Float64>("/doubled", 1);
    ros::Subscriber in = nh.subscribe<std_msgs::Float64>("/input", 1, relay);
    ros::spin();
    return 0;
}

double sum = 0; // the counting node's running sum of /doubled, published on /sum
std_msgs::Float64ConstPtr last;
void keep(const std_msgs::Float64ConstPtr& in) {
    last = in;
}
int sum_main(int argc, char** argv) {
    ros::init(argc, argv, "sum");
    ros::NodeHandle nh;
    int offset = 0;
    nh.param<int>("offset", offset, -1);
    sum = offset;
    ros::Subscriber in = nh.subscribe<std_msgs::Float64>("/doubled", 1, keep);
    ros::Publisher out = nh.advertise<std_msgs::Float64>("/sum", 1);
    ros::Rate rate(100);
    while (ros::ok()) {
        ros::spinOnce();
        if (last) {
            sum += last->data;
            last.reset();
            std_msgs::Float64 message;
            message.data = sum;
            out.publish(message);
        }
        rate.sleep();
    }
    return 0;
}

// A node that answers every second input only, after some work: the driver cannot wait for an answer that
// does not come, and waits until the pipeline is idle instead (wait_until_idle).
std::size_t every_other_taken = 0;
int every_other_main(int argc, char** argv) {
    ros::init(argc, argv, "every_other");
    ros::NodeHandle nh;
    std::size_t seen = 0;
    ros::Subscriber in = nh.subscribe<std_msgs::Float64>(
        "/every_other_in", 1, +[](const std_msgs::Float64ConstPtr&) { ++every_other_taken; });
    ros::Publisher out = nh.advertise<std_msgs::Float64>("/every_other", 1);
    ros::Rate rate(100);
    while (ros::ok()) {
        ros::spinOnce();
        for (; seen < every_other_taken; ++seen) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2)); // work, while the driver waits
            if (seen % 2 == 1) {
                std_msgs::Float64 message;
                message.data = static_cast<double>(seen);
                out.publish(message);
            }
        }
        rate.sleep();
    }
    return 0;
}

std::size_t stuck_count = 0;
void count(const std_msgs::Float64ConstPtr&) {
    ++stuck_count;
}
int stuck_main(int argc, char** argv) { // subscribes, then never takes a message
    ros::init(argc, argv, "stuck");
    ros::NodeHandle nh;
    ros::Subscriber in = nh.subscribe<std_msgs::Float64>("/stuck", 1, count);
    ros::spinOnce(); // ready: it has subscribed
    for (;;)
        std::this_thread::sleep_for(std::chrono::hours(1));
}

int bad_param_main(int argc, char** argv) {
    ros::init(argc, argv, "bad_param");
    ros::NodeHandle nh;
    int lines = 0;
    nh.param<int>("resolution", lines, 1); // 0.5: not an integer
    ros::spin();
    return 0;
}

ros::standin::Message number(double value) {
    auto message = boost::make_shared<std_msgs::Float64>();
    message->data = value;
    return message;
}

} // namespace

int main() {
    std::thread([] { // a stand-in that loses a message would leave wait_until waiting: fail instead
        std::this_thread::sleep_for(std::chrono::seconds(60));
        std::printf("FAIL no answer within 60 s\n");
        std::fflush(stdout);
        std::_Exit(1);
    })
        .detach();
    ros::standin::set_param("offset", 10);
    double answer = 0;
    ros::standin::listen("/sum", typeid(std_msgs::Float64), [&](const ros::standin::Message& m) {
        answer = static_cast<const std_msgs::Float64*>(m.get())->data;
    });
    ros::standin::start_node("relay", relay_main);
    ros::standin::start_node("sum", sum_main);
    expect(ros::standin::wait_for_nodes(2).empty(), "two nodes start and wait for messages");
    double expected = 10; // the offset parameter, then twice each input added
    bool in_step = true;
    for (int i = 1; i <= 50; ++i) {
        expected += 2.0 * i;
        ros::standin::publish("/input", typeid(std_msgs::Float64), number(i));
        const std::string fault = ros::standin::wait_until([&] { return answer == expected; });
        in_step = in_step && fault.empty();
    }
    expect(in_step && answer == 10 + 50 * 51, "50 inputs in lock step through two nodes: sum 2560");
    expect(relative_fault == "relay: the relative name 'relative' on a private NodeHandle (\"~\"): the ROS "
                             "stand-in takes absolute names there",
           "a private NodeHandle takes absolute names (the relay's) and refuses a relative one");

    std::size_t every_other_answers = 0;
    ros::standin::listen("/every_other", typeid(std_msgs::Float64),
                         [&](const ros::standin::Message&) { ++every_other_answers; });
    ros::standin::start_node("every_other", every_other_main);
    expect(ros::standin::wait_for_nodes(3).empty(), "a third node starts");
    bool idle_in_step = true;
    for (std::size_t i = 1; i <= 20; ++i) {
        ros::standin::publish("/every_other_in", typeid(std_msgs::Float64), number(double(i)));
        idle_in_step = idle_in_step && ros::standin::wait_until_idle().empty() &&
                       every_other_answers == i / 2 && every_other_taken == i;
    }
    expect(idle_in_step, "20 inputs to a node answering every second one, waited for by wait_until_idle: "
                         "10 answers, each in step");

    ros::standin::start_node("stuck", stuck_main);
    expect(ros::standin::wait_for_nodes(4).empty(), "a fourth node starts");
    ros::standin::publish("/stuck", typeid(std_msgs::Float64), number(1));
    bool overflow = false;
    try {
        ros::standin::publish("/stuck", typeid(std_msgs::Float64), number(2));
    } catch (const ros::standin::Fault& e) {
        overflow =
            std::string(e.what()) == "/stuck: more than 1 messages wait for node stuck (ROS would drop one)";
    }
    expect(overflow && stuck_count == 0,
           "a second message for a queue of 1 never taken: a Fault, not a drop");

    bool wrong_type = false;
    try {
        ros::standin::publish("/input", typeid(int), boost::make_shared<const int>(1));
    } catch (const ros::standin::Fault& e) {
        wrong_type = std::string(e.what()) == "topic /input used with two message types";
    }
    expect(wrong_type, "a topic used with another message type: a Fault");

    ros::standin::set_param("resolution", 0.5);
    ros::standin::start_node("bad_param", bad_param_main);
    const std::string fault = ros::standin::wait_for_nodes(5); // bad_param never gets there
    expect(fault == "bad_param: parameter resolution is '0.5', not an integer",
           "an int parameter set to 0.5: the node's fault reaches the driver (" + fault + ")");
    std::fflush(stdout);
    std::_Exit(failures == 0 ? 0 : 1);
}
