#include "lamarck_core/body.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace lamarck {

namespace {

constexpr int kModuleTypeCount = 3;

[[noreturn]] void reject(const std::string& what) { throw std::invalid_argument("invalid body: " + what); }

std::string describe(int index, const ModuleSpec& spec) {
  std::ostringstream out;
  out << "module " << index;
  if (spec.type >= 0 && spec.type < kModuleTypeCount) {
    out << " (" << moduleTypeName(static_cast<ModuleType>(spec.type)) << ")";
  }
  return out.str();
}

}  // namespace

int slotCount(ModuleType type) {
  switch (type) {
    case ModuleType::kCore:
      return 4;
    case ModuleType::kBrick:
      return 3;
    case ModuleType::kHinge:
      return 1;
  }
  return 0;
}

int slotQuarterTurns(ModuleType type, int s) {
  switch (type) {
    case ModuleType::kCore:
      // front +x, right -y, back -x, left +y
      return std::array<int, 4>{0, 3, 2, 1}.at(static_cast<std::size_t>(s));
    case ModuleType::kBrick:
      return std::array<int, 3>{0, 1, 3}.at(static_cast<std::size_t>(s));
    case ModuleType::kHinge:
      return 0;
  }
  return 0;
}

std::string moduleTypeName(ModuleType type) {
  switch (type) {
    case ModuleType::kCore:
      return "core";
    case ModuleType::kBrick:
      return "brick";
    case ModuleType::kHinge:
      return "hinge";
  }
  return "unknown";
}

std::string slotName(ModuleType type, int s) {
  switch (type) {
    case ModuleType::kCore:
      return std::array<const char*, 4>{"front", "right", "back", "left"}.at(static_cast<std::size_t>(s));
    case ModuleType::kBrick:
      return std::array<const char*, 3>{"front", "left", "right"}.at(static_cast<std::size_t>(s));
    case ModuleType::kHinge:
      return "attachment";
  }
  return "unknown";
}

IntRotation rotationZ(int quarter_turns) {
  const int q = ((quarter_turns % 4) + 4) % 4;
  const int c = std::array<int, 4>{1, 0, -1, 0}[static_cast<std::size_t>(q)];
  const int s = std::array<int, 4>{0, 1, 0, -1}[static_cast<std::size_t>(q)];
  return IntRotation{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

IntRotation rotationX(int quarter_turns) {
  const int q = ((quarter_turns % 4) + 4) % 4;
  const int c = std::array<int, 4>{1, 0, -1, 0}[static_cast<std::size_t>(q)];
  const int s = std::array<int, 4>{0, 1, 0, -1}[static_cast<std::size_t>(q)];
  return IntRotation{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}

IntRotation multiply(const IntRotation& a, const IntRotation& b) {
  IntRotation r{};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      int sum = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        sum += a[i][k] * b[k][j];
      }
      r[i][j] = sum;
    }
  }
  return r;
}

GridPosition rotate(const IntRotation& r, const GridPosition& v) {
  GridPosition out{};
  for (std::size_t i = 0; i < 3; ++i) {
    out[i] = r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2];
  }
  return out;
}

Body Body::fromSpecs(const std::vector<ModuleSpec>& specs, int max_modules) {
  if (specs.empty()) {
    reject("it has no modules (a body needs a core)");
  }
  if (static_cast<int>(specs.size()) > max_modules) {
    std::ostringstream out;
    out << "it has " << specs.size() << " modules, more than the limit of " << max_modules;
    reject(out.str());
  }
  const int n = static_cast<int>(specs.size());
  int core_index = -1;
  for (int i = 0; i < n; ++i) {
    const ModuleSpec& spec = specs[static_cast<std::size_t>(i)];
    if (spec.type < 0 || spec.type >= kModuleTypeCount) {
      std::ostringstream out;
      out << "module " << i << " has unknown module type " << spec.type << " (known: 0 core, 1 brick, 2 hinge)";
      reject(out.str());
    }
    if (spec.rotation != 0 && spec.rotation != 1) {
      std::ostringstream out;
      out << describe(i, spec) << " has rotation " << spec.rotation << " (must be 0 or 1 quarter turn)";
      reject(out.str());
    }
    if (static_cast<ModuleType>(spec.type) == ModuleType::kCore) {
      if (core_index >= 0) {
        std::ostringstream out;
        out << "modules " << core_index << " and " << i << " are both cores (a body has exactly one core)";
        reject(out.str());
      }
      core_index = i;
      if (spec.rotation != 0) {
        reject("the core (module " + std::to_string(i) + ") has rotation " + std::to_string(spec.rotation) +
               " (the core cannot be rotated)");
      }
      if (spec.parent != -1) {
        std::ostringstream out;
        out << "the core (module " << i << ") has parent " << spec.parent << " (the core must be the root, parent -1)";
        reject(out.str());
      }
    } else if (spec.parent == -1) {
      std::ostringstream out;
      out << describe(i, spec) << " has no parent (only the core may be the root)";
      reject(out.str());
    }
  }
  if (core_index < 0) {
    reject("it has no core module");
  }
  // Parents and slots.
  std::map<std::pair<int, int>, int> slot_users;
  for (int i = 0; i < n; ++i) {
    const ModuleSpec& spec = specs[static_cast<std::size_t>(i)];
    if (i == core_index) {
      continue;
    }
    if (spec.parent < 0 || spec.parent >= n) {
      std::ostringstream out;
      out << describe(i, spec) << " names parent " << spec.parent << ", which does not exist";
      reject(out.str());
    }
    if (spec.parent == i) {
      std::ostringstream out;
      out << describe(i, spec) << " is its own parent (a cycle)";
      reject(out.str());
    }
    const ModuleSpec& parent = specs[static_cast<std::size_t>(spec.parent)];
    const auto parent_type = static_cast<ModuleType>(parent.type);
    if (spec.slot < 0 || spec.slot >= slotCount(parent_type)) {
      std::ostringstream out;
      out << describe(i, spec) << " is attached to slot " << spec.slot << " of module " << spec.parent << " ("
          << moduleTypeName(parent_type) << "), which has slots 0.." << slotCount(parent_type) - 1;
      reject(out.str());
    }
    const auto key = std::make_pair(spec.parent, spec.slot);
    const auto found = slot_users.find(key);
    if (found != slot_users.end()) {
      std::ostringstream out;
      out << "slot " << spec.slot << " (" << slotName(parent_type, spec.slot) << ") of module " << spec.parent
          << " is used twice, by modules " << found->second << " and " << i;
      reject(out.str());
    }
    slot_users[key] = i;
  }
  // Cycles: following parents from any module must reach the core.
  for (int i = 0; i < n; ++i) {
    std::set<int> seen;
    int at = i;
    while (at != core_index) {
      if (!seen.insert(at).second) {
        std::ostringstream out;
        out << "the parents of module " << i << " form a cycle (";
        bool first = true;
        for (int m : seen) {
          out << (first ? "" : ", ") << m;
          first = false;
        }
        out << ") that never reaches the core";
        reject(out.str());
      }
      at = specs[static_cast<std::size_t>(at)].parent;
    }
  }
  // Breadth-first order by slot, with grid positions and orientations.
  std::vector<std::vector<int>> children_of(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (i != core_index) {
      children_of[static_cast<std::size_t>(specs[static_cast<std::size_t>(i)].parent)].push_back(i);
    }
  }
  for (auto& c : children_of) {
    std::sort(c.begin(), c.end(), [&specs](int a, int b) {
      return specs[static_cast<std::size_t>(a)].slot < specs[static_cast<std::size_t>(b)].slot;
    });
  }
  Body body;
  std::vector<int> new_index(static_cast<std::size_t>(n), -1);
  std::deque<int> queue{core_index};
  while (!queue.empty()) {
    const int old = queue.front();
    queue.pop_front();
    const ModuleSpec& spec = specs[static_cast<std::size_t>(old)];
    Module m;
    m.type = static_cast<ModuleType>(spec.type);
    m.rotation = spec.rotation;
    m.slot = old == core_index ? 0 : spec.slot;
    if (old == core_index) {
      m.parent = -1;
      m.orientation = rotationZ(0);
    } else {
      m.parent = new_index[static_cast<std::size_t>(spec.parent)];
      const Module& parent = body.modules_[static_cast<std::size_t>(m.parent)];
      m.depth = parent.depth + 1;
      m.orientation = multiply(multiply(parent.orientation, rotationZ(slotQuarterTurns(parent.type, m.slot))),
                               rotationX(m.rotation));
      const GridPosition step = rotate(m.orientation, GridPosition{1, 0, 0});
      for (std::size_t k = 0; k < 3; ++k) {
        m.grid[k] = parent.grid[k] + step[k];
      }
      body.modules_[static_cast<std::size_t>(m.parent)].children.push_back(static_cast<int>(body.modules_.size()));
    }
    new_index[static_cast<std::size_t>(old)] = static_cast<int>(body.modules_.size());
    body.original_index_.push_back(old);
    if (m.type == ModuleType::kHinge) {
      body.hinges_.push_back(static_cast<int>(body.modules_.size()));
    }
    body.modules_.push_back(m);
    for (int c : children_of[static_cast<std::size_t>(old)]) {
      queue.push_back(c);
    }
  }
  // Two modules in one grid cell would intersect.
  std::map<GridPosition, int> occupant;
  for (std::size_t i = 0; i < body.modules_.size(); ++i) {
    const auto placed = occupant.emplace(body.modules_[i].grid, body.original_index_[i]);
    if (!placed.second) {
      const GridPosition& g = body.modules_[i].grid;
      std::ostringstream out;
      out << "modules " << placed.first->second << " and " << body.original_index_[i] << " occupy the same grid cell ("
          << g[0] << ", " << g[1] << ", " << g[2] << ")";
      reject(out.str());
    }
  }
  return body;
}

int Body::treeDistance(int a, int b) const {
  int da = module(a).depth;
  int db = module(b).depth;
  int distance = 0;
  while (a != b) {
    if (da >= db) {
      a = module(a).parent;
      --da;
    } else {
      b = module(b).parent;
      --db;
    }
    ++distance;
  }
  return distance;
}

std::vector<ModuleSpec> Body::specs() const {
  std::vector<ModuleSpec> out;
  out.reserve(modules_.size());
  for (const Module& m : modules_) {
    out.push_back(ModuleSpec{static_cast<int>(m.type), m.rotation, m.parent, m.slot});
  }
  return out;
}

int Body::count(ModuleType type) const {
  return static_cast<int>(
      std::count_if(modules_.begin(), modules_.end(), [type](const Module& m) { return m.type == type; }));
}

}  // namespace lamarck
