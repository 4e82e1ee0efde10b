#include "common/record/mcap_reader.hpp"

#include <zstd.h>

#include <algorithm>
#include <fstream>

#include "common/record/crc32.hpp"

namespace tcf::record {
namespace {

constexpr std::uint64_t kRecordHead = 1 + 8;              // opcode + content length
constexpr std::uint64_t kFooterBytes = kRecordHead + 20;  // two offsets + the summary CRC
constexpr std::uint64_t kDataEndBytes = kRecordHead + 4;  // the data section CRC

/// Little-endian fields of one record's content; every read is bounds-checked and a short
/// one throws a plain message the reader prefixes with file and offset.
class Cursor {
 public:
  explicit Cursor(std::string_view bytes) : bytes_(bytes) {}

  std::uint64_t le(int n) {
    need(n);
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) {
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[at_ + i])) << (8 * i);
    }
    at_ += n;
    return v;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string_view bytes(std::uint64_t n) {
    need(n);
    const std::string_view out = bytes_.substr(at_, n);
    at_ += n;
    return out;
  }
  std::string str() { return std::string(bytes(u32())); }
  std::string_view rest() { return bytes(bytes_.size() - at_); }
  std::size_t left() const { return bytes_.size() - at_; }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::out_of_range("record shorter than its fields");
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

std::map<std::uint16_t, std::uint64_t> u16_u64_map(Cursor& c) {
  Cursor m(c.bytes(c.u32()));
  std::map<std::uint16_t, std::uint64_t> out;
  while (m.left() > 0) {
    const std::uint16_t k = m.u16();
    out[k] = m.u64();
  }
  return out;
}

SchemaRecord parse_schema(Cursor c) {
  SchemaRecord s;
  s.id = c.u16();
  s.name = c.str();
  s.encoding = c.str();
  s.data = c.str();
  if (s.id == 0) throw std::out_of_range("schema id 0 is reserved");
  return s;
}

ChannelRecord parse_channel(Cursor c) {
  ChannelRecord ch;
  ch.id = c.u16();
  ch.schema_id = c.u16();
  ch.topic = c.str();
  ch.message_encoding = c.str();
  Cursor m(c.bytes(c.u32()));
  while (m.left() > 0) {
    std::string key = m.str();
    ch.metadata[std::move(key)] = m.str();
  }
  return ch;
}

StatisticsRecord parse_statistics(Cursor c) {
  StatisticsRecord s;
  s.message_count = c.u64();
  s.schema_count = c.u16();
  s.channel_count = c.u32();
  c.u32();  // attachment_count
  c.u32();  // metadata_count
  s.chunk_count = c.u32();
  s.message_start_ns = c.u64();
  s.message_end_ns = c.u64();
  s.channel_message_counts = u16_u64_map(c);
  return s;
}

ChunkIndexRecord parse_chunk_index(Cursor c) {
  ChunkIndexRecord i;
  i.message_start_ns = c.u64();
  i.message_end_ns = c.u64();
  i.chunk_start_offset = c.u64();
  i.chunk_length = c.u64();
  i.message_index_offsets = u16_u64_map(c);
  i.message_index_length = c.u64();
  i.compression = c.str();
  i.compressed_size = c.u64();
  i.uncompressed_size = c.u64();
  return i;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw McapError(path + ": cannot open");
  const std::streamoff size = in.tellg();
  if (size < 0) throw McapError(path + ": cannot read (not a regular file?)");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) throw McapError(path + ": read failed");
  return bytes;
}

}  // namespace

McapReader::McapReader(const std::string& path) : McapReader(read_file(path), path) {}

McapReader::McapReader(std::string bytes, std::string name)
    : name_(std::move(name)), bytes_(std::move(bytes)) {
  check_framing();
  if (!indexed_) scan_data_section();
}

void McapReader::fail(std::uint64_t offset, const std::string& reason) const {
  throw McapError(name_ + ": offset " + std::to_string(offset) + ": " + reason);
}

void McapReader::records(
    std::string_view bytes, std::uint64_t base,
    const std::function<void(Opcode, std::string_view, std::uint64_t)>& f) const {
  std::uint64_t at = 0;
  while (at < bytes.size()) {
    if (bytes.size() - at < kRecordHead) fail(base + at, "truncated record header");
    Cursor head(bytes.substr(at, kRecordHead));
    const auto op = static_cast<Opcode>(head.u8());
    const std::uint64_t length = head.u64();
    if (length > bytes.size() - at - kRecordHead) {
      fail(base + at, "record length " + std::to_string(length) + " runs past the end");
    }
    try {
      f(op, bytes.substr(at + kRecordHead, length), base + at);
    } catch (const std::out_of_range& e) {
      fail(base + at, e.what());
    }
    at += kRecordHead + length;
  }
}

void McapReader::check_framing() {
  const std::uint64_t size = bytes_.size();
  if (size < kMagic.size() || std::string_view(bytes_).substr(0, kMagic.size()) != kMagic) {
    fail(0, "not an MCAP file (no MCAP magic at the start)");
  }
  if (size < 2 * kMagic.size() + kFooterBytes + kDataEndBytes ||
      std::string_view(bytes_).substr(size - kMagic.size()) != kMagic) {
    fail(size, "truncated (no footer and closing magic: the recording was not closed)");
  }
  const std::uint64_t footer = size - kMagic.size() - kFooterBytes;
  Cursor f(std::string_view(bytes_).substr(footer, kFooterBytes));
  if (f.u8() != static_cast<std::uint8_t>(Opcode::kFooter) || f.u64() != 20) {
    fail(footer, "no footer record before the closing magic");
  }
  const std::uint64_t summary_start = f.u64();
  const std::uint64_t summary_offset_start = f.u64();
  const std::uint32_t summary_crc = f.u32();
  const std::uint64_t data_limit = summary_start != 0 ? summary_start : footer;
  if (data_limit < kMagic.size() + kDataEndBytes || data_limit > footer ||
      summary_offset_start > footer || (summary_start == 0 && summary_offset_start != 0) ||
      (summary_offset_start != 0 && summary_offset_start < summary_start)) {
    fail(footer, "footer offsets outside the file");
  }
  if (summary_crc != 0) {
    const std::uint64_t from = summary_start != 0 ? summary_start : footer;
    const std::uint64_t to = footer + kFooterBytes - 4;
    if (crc32(std::string_view(bytes_).substr(from, to - from)) != summary_crc) {
      fail(from, "summary CRC mismatch");
    }
  }
  data_end_ = data_limit - kDataEndBytes;
  Cursor d(std::string_view(bytes_).substr(data_end_, kDataEndBytes));
  if (d.u8() != static_cast<std::uint8_t>(Opcode::kDataEnd) || d.u64() != 4) {
    fail(data_end_, "no data end record before the summary");
  }
  const std::uint32_t data_crc = d.u32();
  if (data_crc != 0 && crc32(std::string_view(bytes_).substr(0, data_end_)) != data_crc) {
    fail(data_end_, "data section CRC mismatch");
  }
  const std::string_view data = std::string_view(bytes_).substr(8, data_end_ - 8);
  if (data.empty() || static_cast<Opcode>(data[0]) != Opcode::kHeader) {
    fail(8, "no header record after the magic");
  }
  if (summary_start != 0) read_summary(summary_start, footer);
}

void McapReader::read_summary(std::uint64_t summary_start, std::uint64_t footer_offset) {
  const auto bytes = std::string_view(bytes_).substr(summary_start, footer_offset - summary_start);
  records(bytes, summary_start, [&](Opcode op, std::string_view content, std::uint64_t at) {
    if (op == Opcode::kSchema) {
      SchemaRecord s = parse_schema(Cursor(content));
      summary_.schemas[s.id] = std::move(s);
    } else if (op == Opcode::kChannel) {
      ChannelRecord c = parse_channel(Cursor(content));
      summary_.channels[c.id] = std::move(c);
    } else if (op == Opcode::kStatistics) {
      summary_.statistics = parse_statistics(Cursor(content));
    } else if (op == Opcode::kChunkIndex) {
      ChunkIndexRecord i = parse_chunk_index(Cursor(content));
      if (i.chunk_start_offset < 8 || i.chunk_length > data_end_ ||
          i.chunk_start_offset > data_end_ - i.chunk_length) {
        fail(at, "chunk index points outside the data section");
      }
      summary_.chunk_indexes.push_back(std::move(i));
    }
  });
  std::sort(summary_.chunk_indexes.begin(), summary_.chunk_indexes.end(),
            [](const ChunkIndexRecord& a, const ChunkIndexRecord& b) {
              return a.chunk_start_offset < b.chunk_start_offset;
            });
  indexed_ = !summary_.chunk_indexes.empty();
}

void McapReader::scan_data_section() {
  // No chunk index: the data section's own schemas, channels and chunks.
  const auto data = std::string_view(bytes_).substr(8, data_end_ - 8);
  records(data, 8, [&](Opcode op, std::string_view content, std::uint64_t at) {
    if (op == Opcode::kSchema) {
      SchemaRecord s = parse_schema(Cursor(content));
      summary_.schemas[s.id] = std::move(s);
    } else if (op == Opcode::kChannel) {
      ChannelRecord c = parse_channel(Cursor(content));
      summary_.channels[c.id] = std::move(c);
    } else if (op == Opcode::kChunk) {
      ChunkIndexRecord i;
      i.chunk_start_offset = at;
      i.chunk_length = kRecordHead + content.size();
      summary_.chunk_indexes.push_back(std::move(i));
    }
  });
}

void McapReader::for_each_message(const std::function<void(const McapMessage&)>& f) const {
  std::uint64_t count = 0;
  auto message = [&](std::string_view content, std::uint64_t at) {
    Cursor c(content);
    McapMessage m;
    const std::uint16_t channel_id = c.u16();
    m.sequence = c.u32();
    m.log_time_ns = c.u64();
    m.publish_time_ns = c.u64();
    m.data = c.rest();
    const auto channel = summary_.channels.find(channel_id);
    if (channel == summary_.channels.end()) {
      fail(at, "message on unknown channel " + std::to_string(channel_id));
    }
    m.channel = &channel->second;
    if (m.channel->schema_id != 0) {
      const auto schema = summary_.schemas.find(m.channel->schema_id);
      if (schema == summary_.schemas.end()) {
        fail(at, "channel '" + m.channel->topic + "' names unknown schema " +
                     std::to_string(m.channel->schema_id));
      }
      m.schema = &schema->second;
    }
    ++count;
    f(m);
  };
  auto chunk = [&](std::string_view content, std::uint64_t at) {
    Cursor c(content);
    c.u64();  // message start time
    c.u64();  // message end time
    const std::uint64_t size = c.u64();
    const std::uint32_t crc = c.u32();
    const std::string compression = c.str();
    const std::string_view stored = c.bytes(c.u64());
    if (size > kMaxChunkBytes) fail(at, "chunk of " + std::to_string(size) + " bytes");
    std::string inflated;
    std::string_view plain = stored;
    if (compression == "zstd") {
      inflated.resize(size);
      const std::size_t n = ZSTD_decompress(inflated.data(), size, stored.data(), stored.size());
      if (ZSTD_isError(n)) fail(at, std::string("zstd: ") + ZSTD_getErrorName(n));
      if (n != size) fail(at, "zstd chunk inflates to fewer bytes than its header says");
      plain = inflated;
    } else if (!compression.empty()) {
      fail(at, "unsupported chunk compression '" + compression + "' (none and zstd are read)");
    } else if (plain.size() != size) {
      fail(at, "chunk size differs from its header");
    }
    if (crc != 0 && crc32(plain) != crc) fail(at, "chunk CRC mismatch");
    // Offsets inside a chunk are counted from the chunk record (its records are inflated).
    records(plain, at, [&](Opcode op, std::string_view inner, std::uint64_t) {
      if (op == Opcode::kMessage) message(inner, at);
    });
  };
  if (indexed_) {
    for (const ChunkIndexRecord& i : summary_.chunk_indexes) {
      const std::uint64_t at = i.chunk_start_offset;
      Cursor head(std::string_view(bytes_).substr(at, kRecordHead));
      if (i.chunk_length < kRecordHead || head.u8() != static_cast<std::uint8_t>(Opcode::kChunk) ||
          head.u64() != i.chunk_length - kRecordHead) {
        fail(at, "chunk index does not point at a chunk of its length");
      }
      try {
        chunk(std::string_view(bytes_).substr(at + kRecordHead, i.chunk_length - kRecordHead), at);
      } catch (const std::out_of_range& e) {
        fail(at, e.what());
      }
    }
    if (summary_.statistics && summary_.statistics->message_count != count) {
      fail(data_end_, std::to_string(count) + " messages in the chunks, the statistics say " +
                          std::to_string(summary_.statistics->message_count));
    }
    return;
  }
  const auto data = std::string_view(bytes_).substr(8, data_end_ - 8);
  records(data, 8, [&](Opcode op, std::string_view content, std::uint64_t at) {
    if (op == Opcode::kMessage) message(content, at);
    if (op == Opcode::kChunk) chunk(content, at);
  });
}

}  // namespace tcf::record
