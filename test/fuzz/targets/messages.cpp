#include "messages.hpp"

#include <lamarck_msgs/Evaluate.h>
#include <lamarck_msgs/RobotBody.h>
#include <ros/serialization.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "body_checks.hpp"
#include "lamarck_conversions/conversions.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/cpg.hpp"

namespace lamarck_fuzz {

namespace {

// Smallest wire sizes (bytes) of the elements of the vectors in the two messages.
constexpr std::uint64_t kModuleBytes = 1 + 1 + 4 + 1 + 3 * 4;  // type, rotation, parent, slot, grid
constexpr std::uint64_t kLengthBytes = 4;                      // a vector's or a string's length
constexpr std::uint64_t kFloat64Bytes = 8;
constexpr std::uint64_t kPointBytes = 3 * kFloat64Bytes;
constexpr std::uint64_t kTaskRatesBytes = 3 * kFloat64Bytes;        // duration, control_rate, sample_rate
constexpr std::uint64_t kTaskScalarsBytes = 3 * kFloat64Bytes + 1;  // tolerance, penalty, exponent, steering

/// Walks the wire format far enough to compare each declared length with the bytes left. An
/// input that ends early is left to roscpp, which throws for it.
class LengthWalker {
 public:
  LengthWalker(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  /// Reads a length; false when the bytes end first.
  bool length(std::uint32_t& value) {
    if (size_ - at_ < kLengthBytes) {
      at_ = size_;
      return false;
    }
    std::memcpy(&value, data_ + at_, kLengthBytes);
    at_ += kLengthBytes;
    return true;
  }

  bool fits(std::uint64_t bytes) const { return bytes <= size_ - at_; }

  /// Skips bytes, or to the end when fewer are left.
  void skip(std::uint64_t bytes) { at_ = fits(bytes) ? at_ + static_cast<std::size_t>(bytes) : size_; }

  bool ended() const { return at_ == size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

/// False when a vector of `element_bytes` elements declares more than fit; true otherwise, also
/// when the bytes end.
bool fixedVectorFits(LengthWalker& walker, std::uint64_t element_bytes) {
  std::uint32_t count = 0;
  if (!walker.length(count)) {
    return true;
  }
  if (!walker.fits(count * element_bytes)) {
    return false;
  }
  walker.skip(count * element_bytes);
  return true;
}

bool robotBodyFits(LengthWalker& walker) { return fixedVectorFits(walker, kModuleBytes); }

bool evaluateRequestFits(LengthWalker& walker) {
  // settings and settings_digest (strings) come first, then the body.
  if (!fixedVectorFits(walker, 1) || !fixedVectorFits(walker, 1) || !robotBodyFits(walker)) {
    return false;
  }
  std::uint32_t brains = 0;
  if (!walker.length(brains)) {
    return true;
  }
  if (!walker.fits(brains * kLengthBytes)) {
    return false;
  }
  for (std::uint32_t k = 0; k < brains; ++k) {
    if (!fixedVectorFits(walker, kFloat64Bytes)) {
      return false;
    }
  }
  if (!fixedVectorFits(walker, 1)) {  // the task's kind
    return false;
  }
  walker.skip(kTaskRatesBytes);
  if (!fixedVectorFits(walker, kPointBytes)) {
    return false;
  }
  walker.skip(kTaskScalarsBytes);
  return fixedVectorFits(walker, 1);  // control_timing; heading, lateral_penalty and motion_rate follow
}

template <typename Message>
bool deserialize(const std::uint8_t* data, std::size_t size, Message& msg) {
  // IStream only reads, but takes a non-const pointer.
  ros::serialization::IStream stream(const_cast<std::uint8_t*>(data), static_cast<std::uint32_t>(size));
  try {
    ros::serialization::deserialize(stream, msg);
  } catch (const ros::serialization::StreamOverrunException&) {
    return false;
  }
  return true;
}

bool sameSpecs(const lamarck::Body& a, const lamarck::Body& b) {
  const std::vector<lamarck::ModuleSpec> x = a.specs();
  const std::vector<lamarck::ModuleSpec> y = b.specs();
  if (x.size() != y.size()) {
    return false;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].type != y[i].type || x[i].rotation != y[i].rotation || x[i].parent != y[i].parent ||
        x[i].slot != y[i].slot) {
      return false;
    }
  }
  return true;
}

}  // namespace

bool robotBodyLengthsFit(const std::uint8_t* data, std::size_t size) {
  LengthWalker walker(data, size);
  return robotBodyFits(walker);
}

bool evaluateRequestLengthsFit(const std::uint8_t* data, std::size_t size) {
  LengthWalker walker(data, size);
  return evaluateRequestFits(walker);
}

int fuzzRobotBodyMessage(const std::uint8_t* data, std::size_t size) {
  lamarck_msgs::RobotBody msg;
  if (!robotBodyLengthsFit(data, size) || !deserialize(data, size, msg)) {
    return 0;
  }
  try {
    const lamarck::Body body = lamarck_conversions::bodyFromMsg(msg, kMaxModules);
    exerciseBody(body, {});
    // What the server sends back must decode to the same body.
    const lamarck::Body back = lamarck_conversions::bodyFromMsg(lamarck_conversions::bodyToMsg(body), kMaxModules);
    require(sameSpecs(back, body), "bodyToMsg does not round-trip");
  } catch (const std::invalid_argument&) {
    // The documented rejection of an invalid body.
  }
  return 0;
}

int fuzzEvaluateRequest(const std::uint8_t* data, std::size_t size) {
  lamarck_msgs::Evaluate::Request req;
  if (!evaluateRequestLengthsFit(data, size) || !deserialize(data, size, req)) {
    return 0;
  }
  try {
    const lamarck::TaskConfig task = lamarck_conversions::taskFromMsg(req.task);
    lamarck::validateTask(task);
  } catch (const std::runtime_error&) {
    // The documented rejections: a word an option lacks (taskFromMsg), a bad value (validateTask).
  }
  try {
    const lamarck::Body body = lamarck_conversions::bodyFromMsg(req.body, kMaxModules);
    const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(body, lamarck::CpgConfig{}.neighbour_distance);
    for (const auto& brain : req.brains) {
      // The server refuses a batch with any problem; a vector without one must drive a CPG.
      if (lamarck::checkWeights(layout, brain.weights).empty()) {
        lamarck::CpgNetwork network(layout, brain.weights, lamarck::CpgConfig{}.initial_state);
        network.step(0.2);
      }
    }
  } catch (const std::invalid_argument&) {
    // The documented rejection of an invalid body.
  }
  return 0;
}

}  // namespace lamarck_fuzz
