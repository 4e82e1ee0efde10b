#pragma once
// An MCAP file reader (https://mcap.dev/spec) for TCF's recordings and any conforming file:
// checks the magic at both ends, the footer, the summary (its CRC), the data section's CRC
// (data end record), and every chunk's CRC; decompresses zstd chunks (none too; lz4 is
// refused by name). Messages come in file order: through the summary's chunk indexes when
// it has them, else by scanning the data section. The file is read into memory once
// (a 16T-3R recording is a few MB).
// Nothing is trusted: every length is checked against what is left, so a truncated or
// corrupt file gives an McapError "FILE: offset N: reason", never a crash.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/record/mcap_records.hpp"

namespace tcf::record {

class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct McapSummary {
  std::map<std::uint16_t, SchemaRecord> schemas;    ///< by id
  std::map<std::uint16_t, ChannelRecord> channels;  ///< by id
  std::optional<StatisticsRecord> statistics;
  std::vector<ChunkIndexRecord> chunk_indexes;  ///< in file order
};

/// One message; `data` points into the reader's buffers and is valid during the callback.
struct McapMessage {
  const ChannelRecord* channel = nullptr;
  const SchemaRecord* schema = nullptr;  ///< null: schemaless channel
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::string_view data;
};

class McapReader {
 public:
  /// Reads and checks `path` (magic, footer, summary and its CRC, data CRC). Throws
  /// McapError naming the file.
  explicit McapReader(const std::string& path);
  /// The same on bytes in memory; `name` stands for the file in errors.
  McapReader(std::string bytes, std::string name);

  /// Schemas, channels, statistics and chunk indexes (those of the data section when the
  /// file has no summary; statistics then absent).
  const McapSummary& summary() const { return summary_; }

  /// Calls `f` for every message in file order; chunk CRCs are checked on the way. Throws
  /// McapError (bad chunk, unknown channel) after the messages before the fault.
  void for_each_message(const std::function<void(const McapMessage&)>& f) const;

  /// Chunks are never inflated beyond this (a corrupt size cannot exhaust memory).
  static constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;

 private:
  void check_framing();
  void read_summary(std::uint64_t summary_start, std::uint64_t footer_offset);
  void scan_data_section();
  void records(std::string_view bytes, std::uint64_t base,
               const std::function<void(Opcode, std::string_view, std::uint64_t)>& f) const;
  [[noreturn]] void fail(std::uint64_t offset, const std::string& reason) const;

  std::string name_;
  std::string bytes_;
  std::uint64_t data_end_ = 0;  // offset of the data end record (or of the summary / footer)
  McapSummary summary_;
  bool indexed_ = false;  // the summary has chunk indexes
};

}  // namespace tcf::record
