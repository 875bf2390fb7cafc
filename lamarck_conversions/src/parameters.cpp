#include "lamarck_conversions/parameters.hpp"

#include <stdexcept>

namespace lamarck_conversions {

std::vector<std::string> readNameList(const ros::NodeHandle& nh, const std::string& key,
                                      const std::vector<std::string>& fallback) {
  std::vector<std::string> names;
  if (nh.getParam(key, names)) {
    return names;
  }
  std::string text;
  if (!nh.getParam(key, text)) {
    return fallback;
  }
  return splitNameList(text);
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
  nh.param(prefix + "deadline_factor", s.deadline_factor, s.deadline_factor);
  nh.param(prefix + "deadline_floor", s.deadline_floor, s.deadline_floor);
  nh.param(prefix + "first_deadline", s.first_deadline, s.first_deadline);
  nh.param(prefix + "silence_limit", s.silence_limit, s.silence_limit);
  nh.param("probe_period", s.probe_period, s.probe_period);
  if (!(s.deadline_factor >= 1.0) || !(s.deadline_floor > 0.0) || !(s.first_deadline > 0.0) ||
      !(s.silence_limit > 0.0) || !(s.probe_period > 0.0)) {
    throw std::runtime_error("~" + prefix + "deadline_factor must be at least 1, ~" + prefix + "deadline_floor, ~" +
                             prefix + "first_deadline, ~" + prefix + "silence_limit and ~probe_period positive");
  }
  return s;
}

}  // namespace lamarck_conversions
