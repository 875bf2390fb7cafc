#include "lamarck_conversions/master_watch.hpp"

#include <XmlRpcClient.h>
#include <ros/connection_manager.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/param.h>
#include <ros/ros.h>
#include <ros/xmlrpc_manager.h>

#include <chrono>
#include <stdexcept>

namespace lamarck_conversions {

namespace {

/// Calls this node's own slave API (the XML-RPC server roscpp runs for other nodes and the
/// master): the only public way to list what roscpp has advertised and subscribed.
bool callSelf(const std::string& method, XmlRpc::XmlRpcValue& args, XmlRpc::XmlRpcValue& result) {
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port)) {
    return false;
  }
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  const bool ok = client.execute(method.c_str(), args, result);
  client.close();
  return ok && result.getType() == XmlRpc::XmlRpcValue::TypeArray && result.size() == 3 &&
         static_cast<int>(result[0]) == 1;
}

/// Calls the master; false when it does not answer or refuses.
bool callMaster(const std::string& method, XmlRpc::XmlRpcValue& args, XmlRpc::XmlRpcValue& payload) {
  XmlRpc::XmlRpcValue result;
  return ros::master::execute(method, args, result, payload, false);
}

/// The [topic, type] pairs of the slave API's getPublications / getSubscriptions.
std::vector<std::pair<std::string, std::string>> ownTopics(const std::string& method) {
  XmlRpc::XmlRpcValue args;
  XmlRpc::XmlRpcValue result;
  args[0] = ros::this_node::getName();
  std::vector<std::pair<std::string, std::string>> topics;
  if (!callSelf(method, args, result)) {
    return topics;
  }
  XmlRpc::XmlRpcValue& list = result[2];
  for (int k = 0; k < list.size(); ++k) {
    topics.emplace_back(static_cast<std::string>(list[k][0]), static_cast<std::string>(list[k][1]));
  }
  return topics;
}

}  // namespace

MasterWatch::MasterWatch(std::vector<std::string> services, double period)
    : services_(std::move(services)), period_(period) {
  if (!(period_ > 0.0)) {
    throw std::runtime_error("~master_probe_period must be positive");
  }
  // Read now, while roscpp runs: ros::shutdown() resets the TCP server whose port this is, and
  // asking for the port after that dereferences a null pointer (roscpp's getTCPPort checks none).
  service_api_ =
      "rosrpc://" + ros::network::getHost() + ":" + std::to_string(ros::ConnectionManager::instance()->getTCPPort());
  if (!ros::param::get(ros::this_node::getName(), parameters_)) {
    parameters_ = XmlRpc::XmlRpcValue();
  }
  thread_ = std::thread([this]() { loop(); });
}

MasterWatch::~MasterWatch() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void MasterWatch::loop() {
  bool master_was_down = false;
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, std::chrono::duration<double>(period_));
    // ros::ok() stays true until ros::shutdown() has torn everything down; isShuttingDown() is
    // true from its start, when the node's registrations are withdrawn on purpose.
    if (stopping_ || !ros::ok() || ros::isShuttingDown()) {
      continue;
    }
    lock.unlock();
    bool master_answers = false;
    if (!knownToMaster(master_answers)) {
      if (ros::isShuttingDown()) {
        // The node withdrew its registrations itself: a shutdown began during the probe.
      } else if (master_answers) {
        registerAgain();
        master_was_down = false;
      } else if (!master_was_down) {
        ROS_WARN("%s: the master does not answer; waiting for it", ros::this_node::getName().c_str());
        master_was_down = true;
      }
    } else if (master_was_down) {
      ROS_INFO("%s: the master answers again", ros::this_node::getName().c_str());
      master_was_down = false;
    }
    lock.lock();
  }
}

bool MasterWatch::knownToMaster(bool& master_answers) const {
  XmlRpc::XmlRpcValue args;
  XmlRpc::XmlRpcValue payload;
  args[0] = ros::this_node::getName();
  master_answers = callMaster("getPid", args, payload);
  if (!master_answers) {
    return false;
  }
  args[1] = ros::this_node::getName();
  return callMaster("lookupNode", args, payload) &&
         static_cast<std::string>(payload) == ros::XMLRPCManager::instance()->getServerURI();
}

void MasterWatch::registerAgain() {
  const std::string caller = ros::this_node::getName();
  const std::string caller_api = ros::XMLRPCManager::instance()->getServerURI();
  if (parameters_.valid()) {
    ros::param::set(caller, parameters_);
  }
  int registered = 0;
  XmlRpc::XmlRpcValue payload;
  // The master API's four arguments of a registration: caller, name, type or address, caller API.
  const auto registration = [&caller, &caller_api](const std::string& name, const std::string& what) {
    XmlRpc::XmlRpcValue args;
    args[0] = caller;
    args[1] = name;
    args[2] = what;
    args[3] = caller_api;
    return args;
  };
  for (const auto& [topic, type] : ownTopics("getPublications")) {
    XmlRpc::XmlRpcValue args = registration(topic, type);
    registered += callMaster("registerPublisher", args, payload) ? 1 : 0;
  }
  for (const auto& [topic, type] : ownTopics("getSubscriptions")) {
    XmlRpc::XmlRpcValue args = registration(topic, type);
    if (callMaster("registerSubscriber", args, payload)) {
      ++registered;
      // The master answers with the topic's publishers; roscpp connects to them when told so
      // through its slave API, as the master itself would tell it.
      XmlRpc::XmlRpcValue update;
      XmlRpc::XmlRpcValue result;
      update[0] = std::string("/master");
      update[1] = topic;
      update[2] = payload;
      callSelf("publisherUpdate", update, result);
    }
  }
  for (const std::string& service : services_) {
    XmlRpc::XmlRpcValue args = registration(service, service_api_);
    registered += callMaster("registerService", args, payload) ? 1 : 0;
  }
  ++re_registrations_;
  ROS_WARN("%s: a new master answers: registered %d topics and services again", caller.c_str(), registered);
}

}  // namespace lamarck_conversions
