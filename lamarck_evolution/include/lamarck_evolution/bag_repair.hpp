// Recovery of a run's bag that an evolver left torn (killed or powered off during a write): the
// bag's index is gone or points past the end, but every chunk written before the tear is whole.
//
// The chunks are read one after the other from the start of the file, as rosbag's own
// reindexing does, and stop at the first that is cut off or damaged; the run's messages they
// hold are written into a fresh bag. The torn file is kept beside it, renamed, never overwritten.
#pragma once

#include <cstddef>
#include <string>

namespace lamarck_evolution {

/// What a repair found.
struct BagRepair {
  std::string kept;          ///< where the torn file now is
  std::size_t messages = 0;  ///< the run's messages recovered into the bag
  std::size_t dropped = 0;   ///< messages in whole chunks that were not the run's or did not read
  std::string stopped;       ///< why the scan ended before the end of the file ("" at the end)
};

/// Repairs the torn bag at `path`: the recovered bag takes its place and the torn file is renamed
/// to `path`.torn (or .torn.1, .torn.2, ... when that exists). Throws std::runtime_error, leaving
/// `path` untouched, when nothing can be recovered (no bag header, or no run information).
BagRepair repairTornBag(const std::string& path);

}  // namespace lamarck_evolution
