#pragma once
// An MCAP file writer (https://mcap.dev/spec), single pass, no seeking back:
//   magic, header, [schema | channel | chunk + its message indexes]*, data end (data CRC),
//   summary (schemas, channels, statistics, chunk indexes), summary offsets, footer
//   (summary CRC), magic.
// Messages are buffered into chunks of about `chunk_size_bytes` (zstd-compressed or not),
// each followed by one message index per channel it holds. Nothing wall-clock enters the
// file: the same calls give the same bytes.
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "common/record/crc32.hpp"
#include "common/record/mcap_records.hpp"

namespace tcf::record {

enum class Compression { kNone, kZstd };

/// "none" or "zstd"; throws std::invalid_argument otherwise.
Compression parse_compression(std::string_view name);

struct WriterOptions {
  Compression compression = Compression::kZstd;
  std::size_t chunk_size_bytes = 1u << 20;  ///< uncompressed records per chunk, about
  int zstd_level = 3;
  std::string profile;  ///< "" (no profile), "ros2", ...
  std::string library = "tcf_record";
};

class McapWriter {
 public:
  /// Creates or truncates `path`; throws std::runtime_error naming it if it cannot.
  McapWriter(const std::string& path, WriterOptions options = {});
  /// Closes the file if close() was not called (errors then are swallowed).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Returns the new schema's id (1, 2, ...).
  std::uint16_t add_schema(std::string name, std::string encoding, std::string data);
  /// Returns the new channel's id (0, 1, ...). schema_id 0: schemaless.
  std::uint16_t add_channel(std::uint16_t schema_id, std::string topic,
                            std::string message_encoding,
                            std::map<std::string, std::string> metadata = {});
  /// Appends a message; its sequence number is the channel's count of messages so far.
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::uint64_t publish_time_ns,
             std::string_view data);
  /// Flushes the open chunk, writes data end, summary and footer. Idempotent.
  void close();

  std::uint64_t message_count() const { return stats_.message_count; }

 private:
  void emit(std::string_view bytes);  // to the file, counted in the data CRC while open
  void flush_chunk();
  void write_summary();

  WriterOptions options_;
  std::string path_;
  std::ofstream file_;
  std::uint64_t offset_ = 0;
  Crc32 data_crc_;
  bool closed_ = false;
  std::vector<SchemaRecord> schemas_;
  std::vector<ChannelRecord> channels_;
  std::vector<std::uint32_t> sequences_;  // by channel id
  std::vector<ChunkIndexRecord> chunk_indexes_;
  StatisticsRecord stats_;
  // The open chunk.
  std::string chunk_records_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
};

}  // namespace tcf::record
