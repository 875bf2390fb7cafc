#include "lamarck_evolution/bag_repair.hpp"

#include <bzlib.h>
#include <lamarck_msgs/Generation.h>
#include <lamarck_msgs/Individual.h>
#include <lamarck_msgs/RecordedMotion.h>
#include <lamarck_msgs/RunInfo.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <roslz4/lz4s.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "lamarck_evolution/run_record.hpp"

namespace lamarck_evolution {

namespace {

// The records of rosbag's format 2.0 that a repair meets (op codes of the format).
constexpr std::uint8_t kOpMessage = 0x02;
constexpr std::uint8_t kOpBagHeader = 0x03;
constexpr std::uint8_t kOpChunk = 0x05;
constexpr std::uint8_t kOpConnection = 0x07;
constexpr const char kMagic[] = "#ROSBAG V2.0\n";
// No record of a run's bag comes near this: a larger declared length is damage, not data.
constexpr std::uint32_t kMaxRecordBytes = 1U << 30;

using Fields = std::map<std::string, std::string>;

struct Record {
  Fields header;
  std::string data;
};

struct Connection {
  std::string topic;
  std::string md5sum;
};

std::uint32_t readUint32(const char* p) {
  std::uint32_t value = 0;
  for (int k = 3; k >= 0; --k) {
    value = (value << 8) | static_cast<unsigned char>(p[k]);
  }
  return value;
}

/// The name=value fields of a record header (or of a connection header); false when damaged.
bool parseFields(const std::string& bytes, Fields& fields) {
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    if (bytes.size() - pos < 4) {
      return false;
    }
    const std::uint32_t length = readUint32(bytes.data() + pos);
    pos += 4;
    if (length > bytes.size() - pos) {
      return false;
    }
    const std::string field = bytes.substr(pos, length);
    pos += length;
    const std::size_t equals = field.find('=');
    if (equals == std::string::npos) {
      return false;
    }
    fields[field.substr(0, equals)] = field.substr(equals + 1);
  }
  return true;
}

/// Reads a length-prefixed block from `in`; false when the stream ends before it does.
template <typename Source>
bool readBlock(Source& in, std::string& block) {
  char length_bytes[4];
  if (!in.read(length_bytes, 4)) {
    return false;
  }
  const std::uint32_t length = readUint32(length_bytes);
  if (length > kMaxRecordBytes) {
    return false;
  }
  block.resize(length);
  return length == 0 || static_cast<bool>(in.read(block.data(), length));
}

/// One record (header and data); false when it is cut off or its header is damaged.
template <typename Source>
bool readRecord(Source& in, Record& record) {
  std::string header;
  record.header.clear();
  return readBlock(in, header) && parseFields(header, record.header) && readBlock(in, record.data) &&
         record.header.count("op") == 1 && record.header.at("op").size() == 1;
}

std::uint8_t opOf(const Record& record) { return static_cast<std::uint8_t>(record.header.at("op")[0]); }

/// A chunk's records, uncompressed; false (with the reason) when they cannot be.
bool chunkContents(const Record& chunk, std::string& contents, std::string& why) {
  const auto compression = chunk.header.find("compression");
  const auto size = chunk.header.find("size");
  if (compression == chunk.header.end() || size == chunk.header.end() || size->second.size() != 4) {
    why = "a chunk without its compression or size";
    return false;
  }
  unsigned int length = readUint32(size->second.data());
  if (length > kMaxRecordBytes) {
    why = "a chunk of a damaged size";
    return false;
  }
  if (compression->second == "none") {
    contents = chunk.data;
    if (contents.size() != length) {
      why = "a chunk shorter than it says";
      return false;
    }
    return true;
  }
  contents.assign(length, '\0');
  std::string input = chunk.data;
  if (compression->second == "lz4") {
    if (roslz4_buffToBuffDecompress(input.data(), static_cast<unsigned int>(input.size()), contents.data(), &length) !=
            ROSLZ4_OK ||
        length != contents.size()) {
      why = "an LZ4 chunk that does not decompress";
      return false;
    }
    return true;
  }
  if (compression->second == "bz2") {
    if (BZ2_bzBuffToBuffDecompress(contents.data(), &length, input.data(), static_cast<unsigned int>(input.size()), 0,
                                   0) != BZ_OK ||
        length != contents.size()) {
      why = "a BZ2 chunk that does not decompress";
      return false;
    }
    return true;
  }
  why = "a chunk compressed with '" + compression->second + "'";
  return false;
}

/// Writes a recorded message of type M again, if the connection is of that type.
template <typename M>
bool rewrite(rosbag::Bag& out, const Connection& connection, const ros::Time& stamp, std::string& data) {
  if (connection.md5sum != ros::message_traits::MD5Sum<M>::value()) {
    return false;
  }
  M msg;
  ros::serialization::IStream stream(reinterpret_cast<std::uint8_t*>(data.data()),
                                     static_cast<std::uint32_t>(data.size()));
  ros::serialization::deserialize(stream, msg);
  out.write(connection.topic, stamp, msg);
  return true;
}

bool rewriteRunMessage(rosbag::Bag& out, const Connection& connection, const ros::Time& stamp, std::string& data) {
  if (connection.topic == kRunInfoTopic) {
    return rewrite<lamarck_msgs::RunInfo>(out, connection, stamp, data);
  }
  if (connection.topic == kIndividualsTopic) {
    return rewrite<lamarck_msgs::Individual>(out, connection, stamp, data);
  }
  if (connection.topic == kGenerationsTopic) {
    return rewrite<lamarck_msgs::Generation>(out, connection, stamp, data);
  }
  if (connection.topic == kMotionsTopic) {
    return rewrite<lamarck_msgs::RecordedMotion>(out, connection, stamp, data);
  }
  return false;
}

/// The messages of one whole chunk, into `out`.
void copyChunk(const std::string& contents, std::map<std::uint32_t, Connection>& connections, rosbag::Bag& out,
               BagRepair& repair, bool& has_info) {
  std::istringstream in(contents);
  Record record;
  while (in.peek() != std::char_traits<char>::eof()) {
    if (!readRecord(in, record)) {
      ++repair.dropped;  // cannot happen in a chunk that decompressed whole; counted if it does
      return;
    }
    const auto conn = record.header.find("conn");
    if (conn == record.header.end() || conn->second.size() != 4) {
      continue;
    }
    const std::uint32_t id = readUint32(conn->second.data());
    if (opOf(record) == kOpConnection) {
      // The topic is in the record's header, the type's checksum in the connection header it holds.
      Fields fields;
      const auto topic = record.header.find("topic");
      if (topic != record.header.end() && parseFields(record.data, fields)) {
        connections[id] = Connection{topic->second, fields["md5sum"]};
      }
    } else if (opOf(record) == kOpMessage) {
      const auto time = record.header.find("time");
      const auto connection = connections.find(id);
      if (time == record.header.end() || time->second.size() != 8 || connection == connections.end()) {
        ++repair.dropped;
        continue;
      }
      const ros::Time stamp(readUint32(time->second.data()), readUint32(time->second.data() + 4));
      try {
        if (rewriteRunMessage(out, connection->second, stamp, record.data)) {
          ++repair.messages;
          has_info = has_info || connection->second.topic == kRunInfoTopic;
        } else {
          ++repair.dropped;
        }
      } catch (const ros::Exception&) {
        ++repair.dropped;  // a message shorter than its type
      }
    }
  }
}

std::string keptName(const std::string& path) {
  std::string kept = path + ".torn";
  for (int k = 1; std::filesystem::exists(kept); ++k) {
    kept = path + ".torn." + std::to_string(k);
  }
  return kept;
}

}  // namespace

BagRepair repairTornBag(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error("cannot open the bag " + path);
  }
  char magic[sizeof(kMagic) - 1];
  Record record;
  if (!in.read(magic, sizeof(magic)) || std::memcmp(magic, kMagic, sizeof(magic)) != 0) {
    throw std::runtime_error("the bag " + path + " cannot be recovered: it does not start as a rosbag 2.0 file");
  }
  if (!readRecord(in, record) || opOf(record) != kOpBagHeader) {
    throw std::runtime_error("the bag " + path + " cannot be recovered: its header is cut off or damaged");
  }
  const std::string recovered = path + ".recovering";
  std::filesystem::remove(recovered);
  BagRepair repair;
  bool has_info = false;
  {
    rosbag::Bag out;
    out.setCompression(rosbag::compression::LZ4);
    out.open(recovered, rosbag::bagmode::Write);
    std::map<std::uint32_t, Connection> connections;
    std::string contents;
    // Chunks, each followed by its index records; after the last one the bag's index (connection
    // and chunk records). A tear leaves the last chunk cut off, or the index, or both.
    while (in.peek() != std::char_traits<char>::eof()) {
      const auto at = static_cast<long long>(in.tellg());
      if (!readRecord(in, record)) {
        repair.stopped = "a record cut off or damaged at byte " + std::to_string(at);
        break;
      }
      if (opOf(record) != kOpChunk) {
        continue;
      }
      std::string why;
      if (!chunkContents(record, contents, why)) {
        repair.stopped = why;
        break;
      }
      copyChunk(contents, connections, out, repair, has_info);
    }
    out.close();
  }
  if (!has_info) {
    std::filesystem::remove(recovered);
    throw std::runtime_error("the bag " + path + " cannot be recovered: no run information survives in it");
  }
  repair.kept = keptName(path);
  std::filesystem::rename(path, repair.kept);
  std::filesystem::rename(recovered, path);
  return repair;
}

}  // namespace lamarck_evolution
