// A node that outlives its master. ROS 1's master keeps every registration in memory, and roscpp
// registers a node's topics and services once, at advertise time: after a master is restarted
// no one can find the node again, although it still runs and its connections still work. A
// MasterWatch probes the master every period and, when a master answers that does not know this
// node (a new one, or one that lost it), registers again everything the node offers: its
// publications, its subscriptions (with the publishers the master names), the services it was
// given and its private parameters as they were at start. Calls in flight are not touched: they
// go over connections between the nodes, not through the master. While roscpp shuts down (it
// unregisters everything first, so the master stops knowing the node) nothing is registered.
#pragma once

#include <XmlRpcValue.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace lamarck_conversions {

class MasterWatch {
 public:
  /// Starts probing every `period` seconds (> 0) in a thread of its own. `services` are the
  /// resolved names of the services the node advertises (ros::ServiceServer::getService()).
  MasterWatch(std::vector<std::string> services, double period);
  ~MasterWatch();
  MasterWatch(const MasterWatch&) = delete;
  MasterWatch& operator=(const MasterWatch&) = delete;

  /// How many times the node registered again (for logs and tests).
  int reRegistrations() const { return re_registrations_; }

 private:
  void loop();
  /// True when the master answers and knows this node at this node's URI.
  bool knownToMaster(bool& master_answers) const;
  void registerAgain();

  std::vector<std::string> services_;
  std::string service_api_;  // rosrpc://host:port of this node's services, read at start
  double period_;
  XmlRpc::XmlRpcValue parameters_;  // the private namespace at start
  std::atomic<int> re_registrations_{0};
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace lamarck_conversions
