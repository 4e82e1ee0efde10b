#include "common/record/mcap_records.hpp"

namespace tcf::record {

void Bytes::le(std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<char>((v >> (8 * i)) & 0xFFu));
}

void Bytes::str(std::string_view s) {
  u32(static_cast<std::uint32_t>(s.size()));
  out_.append(s);
}

std::string record(Opcode op, std::string_view content) {
  Bytes b;
  b.u8(static_cast<std::uint8_t>(op));
  b.u64(content.size());
  b.raw(content);
  return b.take();
}

namespace {

/// Map<uint16, uint64>: uint32 byte length, then key-value pairs in key order.
void u16_u64_map(Bytes& b, const std::map<std::uint16_t, std::uint64_t>& m) {
  b.u32(static_cast<std::uint32_t>(m.size() * (2 + 8)));
  for (const auto& [k, v] : m) {
    b.u16(k);
    b.u64(v);
  }
}

}  // namespace

std::string header_record(std::string_view profile, std::string_view library) {
  Bytes b;
  b.str(profile);
  b.str(library);
  return record(Opcode::kHeader, b.str());
}

std::string schema_record(const SchemaRecord& s) {
  Bytes b;
  b.u16(s.id);
  b.str(s.name);
  b.str(s.encoding);
  b.str(s.data);
  return record(Opcode::kSchema, b.str());
}

std::string channel_record(const ChannelRecord& c) {
  Bytes b;
  b.u16(c.id);
  b.u16(c.schema_id);
  b.str(c.topic);
  b.str(c.message_encoding);
  Bytes meta;
  for (const auto& [k, v] : c.metadata) {
    meta.str(k);
    meta.str(v);
  }
  b.u32(static_cast<std::uint32_t>(meta.str().size()));
  b.raw(meta.str());
  return record(Opcode::kChannel, b.str());
}

std::string message_record(const MessageRecord& m) {
  Bytes b;
  b.u16(m.channel_id);
  b.u32(m.sequence);
  b.u64(m.log_time_ns);
  b.u64(m.publish_time_ns);
  b.raw(m.data);  // the rest of the record, no length prefix
  return record(Opcode::kMessage, b.str());
}

std::string chunk_record(std::uint64_t start_ns, std::uint64_t end_ns,
                         std::uint64_t uncompressed_size, std::uint32_t uncompressed_crc,
                         std::string_view compression, std::string_view records) {
  Bytes b;
  b.u64(start_ns);
  b.u64(end_ns);
  b.u64(uncompressed_size);
  b.u32(uncompressed_crc);
  b.str(compression);
  b.u64(records.size());
  b.raw(records);
  return record(Opcode::kChunk, b.str());
}

std::string message_index_record(
    std::uint16_t channel_id, const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries) {
  Bytes b;
  b.u16(channel_id);
  b.u32(static_cast<std::uint32_t>(entries.size() * 16));
  for (const auto& [time_ns, offset] : entries) {
    b.u64(time_ns);
    b.u64(offset);
  }
  return record(Opcode::kMessageIndex, b.str());
}

std::string chunk_index_record(const ChunkIndexRecord& c) {
  Bytes b;
  b.u64(c.message_start_ns);
  b.u64(c.message_end_ns);
  b.u64(c.chunk_start_offset);
  b.u64(c.chunk_length);
  u16_u64_map(b, c.message_index_offsets);
  b.u64(c.message_index_length);
  b.str(c.compression);
  b.u64(c.compressed_size);
  b.u64(c.uncompressed_size);
  return record(Opcode::kChunkIndex, b.str());
}

std::string statistics_record(const StatisticsRecord& s) {
  Bytes b;
  b.u64(s.message_count);
  b.u16(s.schema_count);
  b.u32(s.channel_count);
  b.u32(0);  // attachment_count
  b.u32(0);  // metadata_count
  b.u32(s.chunk_count);
  b.u64(s.message_start_ns);
  b.u64(s.message_end_ns);
  u16_u64_map(b, s.channel_message_counts);
  return record(Opcode::kStatistics, b.str());
}

std::string summary_offset_record(Opcode group, std::uint64_t start, std::uint64_t length) {
  Bytes b;
  b.u8(static_cast<std::uint8_t>(group));
  b.u64(start);
  b.u64(length);
  return record(Opcode::kSummaryOffset, b.str());
}

std::string data_end_record(std::uint32_t data_section_crc) {
  Bytes b;
  b.u32(data_section_crc);
  return record(Opcode::kDataEnd, b.str());
}

std::string footer_record_prefix(std::uint64_t summary_start, std::uint64_t summary_offset_start) {
  Bytes b;
  b.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  b.u64(8 + 8 + 4);
  b.u64(summary_start);
  b.u64(summary_offset_start);
  return b.take();
}

}  // namespace tcf::record
