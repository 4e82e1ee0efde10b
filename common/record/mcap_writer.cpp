#include "common/record/mcap_writer.hpp"

#include <zstd.h>

#include <algorithm>
#include <stdexcept>

namespace tcf::record {

Compression parse_compression(std::string_view name) {
  if (name == "none") return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  throw std::invalid_argument("unknown compression '" + std::string(name) +
                              "' (expected none or zstd)");
}

namespace {

std::string zstd_compress(std::string_view in, int level) {
  std::string out(ZSTD_compressBound(in.size()), '\0');
  const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), level);
  if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

}  // namespace

McapWriter::McapWriter(const std::string& path, WriterOptions options)
    : options_(std::move(options)), path_(path), file_(path, std::ios::binary | std::ios::trunc) {
  if (!file_) throw std::runtime_error(path + ": cannot open for writing");
  emit(kMagic);
  emit(header_record(options_.profile, options_.library));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
  }
}

void McapWriter::emit(std::string_view bytes) {
  file_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!file_) throw std::runtime_error(path_ + ": write failed");
  data_crc_.update(bytes);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::add_schema(std::string name, std::string encoding, std::string data) {
  SchemaRecord s{static_cast<std::uint16_t>(schemas_.size() + 1), std::move(name),
                 std::move(encoding), std::move(data)};
  emit(schema_record(s));
  schemas_.push_back(std::move(s));
  return schemas_.back().id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string topic,
                                      std::string message_encoding,
                                      std::map<std::string, std::string> metadata) {
  if (schema_id > schemas_.size()) throw std::invalid_argument("unknown schema id");
  ChannelRecord c{static_cast<std::uint16_t>(channels_.size()), schema_id, std::move(topic),
                  std::move(message_encoding), std::move(metadata)};
  emit(channel_record(c));
  channels_.push_back(std::move(c));
  sequences_.push_back(0);
  return channels_.back().id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::string_view data) {
  if (closed_) throw std::logic_error("McapWriter::write after close");
  if (channel_id >= channels_.size()) throw std::invalid_argument("unknown channel id");
  if (chunk_records_.empty()) {
    chunk_start_ns_ = log_time_ns;
    chunk_end_ns_ = log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_records_.size());
  chunk_records_ +=
      message_record({channel_id, sequences_[channel_id]++, log_time_ns, publish_time_ns, data});
  if (stats_.message_count == 0) {
    stats_.message_start_ns = log_time_ns;
    stats_.message_end_ns = log_time_ns;
  }
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  stats_.message_start_ns = std::min(stats_.message_start_ns, log_time_ns);
  stats_.message_end_ns = std::max(stats_.message_end_ns, log_time_ns);
  if (chunk_records_.size() >= options_.chunk_size_bytes) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_records_.empty()) return;
  const bool zstd = options_.compression == Compression::kZstd;
  const std::string compressed = zstd ? zstd_compress(chunk_records_, options_.zstd_level) : "";
  const std::string_view stored = zstd ? std::string_view(compressed) : chunk_records_;
  ChunkIndexRecord index;
  index.message_start_ns = chunk_start_ns_;
  index.message_end_ns = chunk_end_ns_;
  index.chunk_start_offset = offset_;
  index.compression = zstd ? "zstd" : "";
  index.compressed_size = stored.size();
  index.uncompressed_size = chunk_records_.size();
  const std::string chunk = chunk_record(chunk_start_ns_, chunk_end_ns_, chunk_records_.size(),
                                         crc32(chunk_records_), index.compression, stored);
  index.chunk_length = chunk.size();
  emit(chunk);
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel_id, entries] : chunk_index_) {
    index.message_index_offsets[channel_id] = offset_;
    emit(message_index_record(channel_id, entries));
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_records_.clear();
  chunk_index_.clear();
}

void McapWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_chunk();
  emit(data_end_record(data_crc_.value()));
  write_summary();
  file_.close();
  if (!file_) throw std::runtime_error(path_ + ": close failed");
}

void McapWriter::write_summary() {
  const std::uint64_t summary_start = offset_;
  Crc32 summary_crc;
  std::vector<std::pair<Opcode, std::pair<std::uint64_t, std::uint64_t>>> groups;
  auto group = [&](Opcode op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = offset_;
    for (const std::string& r : records) {
      emit(r);
      summary_crc.update(r);
    }
    groups.push_back({op, {start, offset_ - start}});
  };
  std::vector<std::string> records;
  for (const SchemaRecord& s : schemas_) records.push_back(schema_record(s));
  group(Opcode::kSchema, records);
  records.clear();
  for (const ChannelRecord& c : channels_) records.push_back(channel_record(c));
  group(Opcode::kChannel, records);
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  group(Opcode::kStatistics, {statistics_record(stats_)});
  records.clear();
  for (const ChunkIndexRecord& c : chunk_indexes_) records.push_back(chunk_index_record(c));
  group(Opcode::kChunkIndex, records);
  const std::uint64_t summary_offset_start = offset_;
  for (const auto& [op, range] : groups) {
    const std::string r = summary_offset_record(op, range.first, range.second);
    emit(r);
    summary_crc.update(r);
  }
  const std::string footer = footer_record_prefix(summary_start, summary_offset_start);
  summary_crc.update(footer);
  Bytes tail;
  tail.raw(footer);
  tail.u32(summary_crc.value());
  tail.raw(kMagic);
  emit(tail.str());
}

}  // namespace tcf::record
