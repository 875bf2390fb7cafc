#include "lamarck_conversions/parameters.hpp"

#include <ros/this_node.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <cmath>
#include <sstream>

namespace lamarck_conversions {

namespace {

/// A parameter's value as a message shows it: text quoted, numbers as they are.
std::string describeValue(XmlRpc::XmlRpcValue& value) {
  std::ostringstream text;
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeString:
      text << '"' << static_cast<std::string&>(value) << "\" (text)";
      break;
    case XmlRpc::XmlRpcValue::TypeBoolean:
      text << (static_cast<bool&>(value) ? "true" : "false") << " (a boolean)";
      break;
    case XmlRpc::XmlRpcValue::TypeInt:
      text << static_cast<int&>(value);
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      text << static_cast<double&>(value);
      break;
    case XmlRpc::XmlRpcValue::TypeArray:
      text << "a list";
      break;
    case XmlRpc::XmlRpcValue::TypeStruct:
      text << "a dictionary";
      break;
    default:
      text << "a value of another kind";
  }
  return text.str();
}

[[noreturn]] void refuse(const ros::NodeHandle& nh, const std::string& key, XmlRpc::XmlRpcValue& value,
                         const std::string& expected) {
  // The private namespace's parameters as the usage lines name them.
  const bool is_private = nh.getNamespace().size() > 1 && nh.getNamespace() == ros::this_node::getName();
  throw ParameterError((is_private ? "~" + key : nh.resolveName(key)) + " is " + describeValue(value) + "; expected " +
                       expected);
}

std::string describeBound(const Bound& bound) {
  if (std::isinf(bound.value)) {
    return "";
  }
  std::ostringstream text;
  text << (bound.inclusive ? " >= " : " > ") << bound.value;
  return text.str();
}

}  // namespace

int readInt(const ros::NodeHandle& nh, const std::string& key, int fallback, int minimum) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(key, value)) {
    return fallback;
  }
  const std::string expected =
      "an integer" + (minimum == std::numeric_limits<int>::min() ? "" : " >= " + std::to_string(minimum));
  if (value.getType() != XmlRpc::XmlRpcValue::TypeInt || static_cast<int&>(value) < minimum) {
    refuse(nh, key, value, expected);
  }
  return static_cast<int&>(value);
}

double readDouble(const ros::NodeHandle& nh, const std::string& key, double fallback, Bound bound) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(key, value)) {
    return fallback;
  }
  double number = 0.0;
  if (value.getType() == XmlRpc::XmlRpcValue::TypeInt) {
    number = static_cast<int&>(value);
  } else if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble) {
    number = static_cast<double&>(value);
  } else {
    refuse(nh, key, value, "a number" + describeBound(bound));
  }
  const bool admitted = bound.inclusive ? number >= bound.value : number > bound.value;
  if (!std::isfinite(number) || !admitted) {
    refuse(nh, key, value, "a finite number" + describeBound(bound));
  }
  return number;
}

std::string readString(const ros::NodeHandle& nh, const std::string& key, const std::string& fallback) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(key, value)) {
    return fallback;
  }
  if (value.getType() != XmlRpc::XmlRpcValue::TypeString) {
    refuse(nh, key, value, "text");
  }
  return static_cast<std::string&>(value);
}

std::vector<std::string> readNameList(const ros::NodeHandle& nh, const std::string& key,
                                      const std::vector<std::string>& fallback) {
  XmlRpc::XmlRpcValue value;
  if (!nh.getParam(key, value)) {
    return fallback;
  }
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString) {
    return splitNameList(static_cast<std::string&>(value));
  }
  const std::string expected = "a list of names or one text \"a,b\"";
  if (value.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    refuse(nh, key, value, expected);
  }
  std::vector<std::string> names;
  for (int i = 0; i < value.size(); ++i) {
    if (value[i].getType() != XmlRpc::XmlRpcValue::TypeString) {
      refuse(nh, key, value, expected + " (item " + std::to_string(i + 1) + " is " + describeValue(value[i]) + ")");
    }
    names.push_back(static_cast<std::string&>(value[i]));
  }
  return names;
}

std::string siblingName(const std::string& name, const std::string& sibling) {
  const std::size_t slash = name.find_last_of('/');
  return slash == std::string::npos ? sibling : name.substr(0, slash + 1) + sibling;
}

std::vector<std::string> splitNameList(const std::string& text) {
  std::vector<std::string> names;
  std::string current;
  for (char c : text + ",") {
    if (c == ',') {
      if (!current.empty()) {
        names.push_back(current);
      }
      current.clear();
    } else if (c != '[' && c != ']' && c != ' ' && c != '\'' && c != '"') {
      current += c;
    }
  }
  return names;
}

lamarck::DispatchSettings readDeadlines(const ros::NodeHandle& nh, const std::string& prefix,
                                        lamarck::DispatchSettings defaults) {
  lamarck::DispatchSettings s = defaults;
  s.deadline_factor = readDouble(nh, prefix + "deadline_factor", s.deadline_factor, atLeast(1.0));
  s.deadline_floor = readDouble(nh, prefix + "deadline_floor", s.deadline_floor, above(0.0));
  s.first_deadline = readDouble(nh, prefix + "first_deadline", s.first_deadline, above(0.0));
  s.silence_limit = readDouble(nh, prefix + "silence_limit", s.silence_limit, above(0.0));
  s.probe_period = readDouble(nh, "probe_period", s.probe_period, above(0.0));
  return s;
}

}  // namespace lamarck_conversions
