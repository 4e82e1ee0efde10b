#pragma once
// The MCAP records TCF writes, serialised to their wire form (spec: "Records" and
// "Serialization"): little-endian integers, strings and byte arrays with a uint32 length,
// maps and arrays with a uint32 byte length; each record is opcode (uint8), content length
// (uint64), content.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tcf::record {

/// "\x89MCAP0\r\n": the first and last 8 bytes of every MCAP file.
inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// Little-endian field writer into a byte string.
class Bytes {
 public:
  void u8(std::uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  /// uint32 length + bytes (strings and Schema data).
  void str(std::string_view s);
  void raw(std::string_view s) { out_.append(s); }
  const std::string& str() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void le(std::uint64_t v, int bytes);
  std::string out_;
};

/// opcode + uint64 length + content.
std::string record(Opcode op, std::string_view content);

struct SchemaRecord {
  std::uint16_t id = 0;  ///< > 0
  std::string name;
  std::string encoding;  ///< "ros2idl", "jsonschema", ...
  std::string data;
};

struct ChannelRecord {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;  ///< 0: no schema
  std::string topic;
  std::string message_encoding;  ///< "cdr", "json", ...
  std::map<std::string, std::string> metadata;
};

struct MessageRecord {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::string_view data;
};

struct ChunkIndexRecord {
  std::uint64_t message_start_ns = 0, message_end_ns = 0;
  std::uint64_t chunk_start_offset = 0, chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;  ///< channel -> file offset
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0, uncompressed_size = 0;
};

struct StatisticsRecord {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_ns = 0, message_end_ns = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

std::string header_record(std::string_view profile, std::string_view library);
std::string schema_record(const SchemaRecord& s);
std::string channel_record(const ChannelRecord& c);
std::string message_record(const MessageRecord& m);
/// Chunk: times, uncompressed size and CRC, compression, uint64 length + the records.
std::string chunk_record(std::uint64_t start_ns, std::uint64_t end_ns,
                         std::uint64_t uncompressed_size, std::uint32_t uncompressed_crc,
                         std::string_view compression, std::string_view records);
/// Message index of one channel: (log time, offset in the uncompressed chunk records).
std::string message_index_record(
    std::uint16_t channel_id, const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries);
std::string chunk_index_record(const ChunkIndexRecord& c);
std::string statistics_record(const StatisticsRecord& s);
std::string summary_offset_record(Opcode group, std::uint64_t start, std::uint64_t length);
std::string data_end_record(std::uint32_t data_section_crc);
/// Footer without its trailing summary CRC field: the CRC covers these bytes too.
std::string footer_record_prefix(std::uint64_t summary_start, std::uint64_t summary_offset_start);

}  // namespace tcf::record
