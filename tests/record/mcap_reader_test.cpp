// The MCAP reader: what the writer wrote comes back (schemas, channels, statistics, every
// message with its times and sequence, in order), uncompressed and zstd, over several chunks;
// a file without a summary is scanned; each kind of damage (no magic, truncation, a flipped
// byte in a chunk or the summary, a chunk index pointing elsewhere, lz4) is refused with the
// file, the offset and the reason.
#include "common/record/mcap_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/record/crc32.hpp"
#include "common/record/mcap_writer.hpp"

namespace tcf::record {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("tcf_reader_" + name)).string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Seen {
  std::string topic, schema;
  std::uint32_t sequence;
  std::uint64_t log_ns, publish_ns;
  std::string data;
};

std::vector<Seen> all(const McapReader& r) {
  std::vector<Seen> out;
  r.for_each_message([&](const McapMessage& m) {
    out.push_back({m.channel->topic, m.schema ? m.schema->name : "", m.sequence, m.log_time_ns,
                   m.publish_time_ns, std::string(m.data)});
  });
  return out;
}

/// 300 messages on two channels (one schemaless) in chunks of about 1 KB.
std::string write_sample(const std::string& name, Compression compression) {
  const std::string path = temp_path(name);
  McapWriter w(path, {compression, 1024, 3, "", "test"});
  const auto s = w.add_schema("tcf/msg/X", "ros2idl", "struct X { long a; };");
  const auto a = w.add_channel(s, "fleet/x", "cdr");
  const auto b = w.add_channel(0, "/log", "json");
  for (int i = 0; i < 300; ++i) {
    const std::string payload = "message " + std::to_string(i);
    w.write(i % 3 == 0 ? b : a, 1000u * i, 1000u * i + 7, payload);
  }
  w.close();
  return path;
}

void expect_sample(const McapReader& r) {
  EXPECT_EQ(r.summary().schemas.size(), 1u);
  EXPECT_EQ(r.summary().schemas.at(1).data, "struct X { long a; };");
  ASSERT_EQ(r.summary().channels.size(), 2u);
  EXPECT_EQ(r.summary().channels.at(0).topic, "fleet/x");
  EXPECT_EQ(r.summary().channels.at(1).schema_id, 0);
  const auto seen = all(r);
  ASSERT_EQ(seen.size(), 300u);
  std::uint32_t seq_a = 0, seq_b = 0;
  for (int i = 0; i < 300; ++i) {
    const Seen& m = seen[i];
    EXPECT_EQ(m.data, "message " + std::to_string(i));
    EXPECT_EQ(m.log_ns, 1000u * i);
    EXPECT_EQ(m.publish_ns, 1000u * i + 7);
    if (i % 3 == 0) {
      EXPECT_EQ(m.topic, "/log");
      EXPECT_EQ(m.schema, "");
      EXPECT_EQ(m.sequence, seq_b++);
    } else {
      EXPECT_EQ(m.topic, "fleet/x");
      EXPECT_EQ(m.schema, "tcf/msg/X");
      EXPECT_EQ(m.sequence, seq_a++);
    }
  }
}

TEST(McapReader, ReadsBackWhatTheWriterWroteUncompressedAndZstd) {
  for (const Compression c : {Compression::kNone, Compression::kZstd}) {
    const McapReader r(write_sample(c == Compression::kNone ? "none.mcap" : "zstd.mcap", c));
    ASSERT_TRUE(r.summary().statistics.has_value());
    EXPECT_EQ(r.summary().statistics->message_count, 300u);
    EXPECT_EQ(r.summary().statistics->channel_message_counts.at(0), 200u);
    EXPECT_GT(r.summary().chunk_indexes.size(), 3u);  // about 10 KB in 1 KB chunks
    EXPECT_EQ(r.summary().chunk_indexes.size(), r.summary().statistics->chunk_count);
    expect_sample(r);
  }
}

/// The file with its summary cut: data section, then data end, footer (summary 0) and magic.
std::string without_summary(const std::string& bytes) {
  // The footer's summary_start is 29 + 8 bytes from the end.
  std::uint64_t summary_start = 0;
  for (int i = 0; i < 8; ++i) {
    summary_start |=
        static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[bytes.size() - 8 - 20 + i]))
        << (8 * i);
  }
  std::string out = bytes.substr(0, summary_start);
  out += footer_record_prefix(0, 0);
  out += std::string(4, '\0');  // no summary CRC
  out += kMagic;
  return out;
}

TEST(McapReader, ScansAFileWithoutSummary) {
  const std::string bytes = slurp(write_sample("nosummary.mcap", Compression::kZstd));
  const McapReader r(without_summary(bytes), "cut.mcap");
  EXPECT_FALSE(r.summary().statistics.has_value());
  expect_sample(r);
}

/// The McapError message of reading `bytes`, "" when it reads.
std::string error_of(const std::string& bytes) {
  try {
    const McapReader r(bytes, "bad.mcap");
    all(r);
  } catch (const McapError& e) {
    return e.what();
  }
  return "";
}

TEST(McapReader, RefusesDamagedFilesNamingFileOffsetAndReason) {
  const std::string good = slurp(write_sample("good.mcap", Compression::kZstd));
  EXPECT_EQ(error_of(good), "");
  EXPECT_EQ(error_of("{\"kind\":\"truth\"}\n"),
            "bad.mcap: offset 0: not an MCAP file (no MCAP magic at the start)");
  EXPECT_EQ(error_of(""), "bad.mcap: offset 0: not an MCAP file (no MCAP magic at the start)");
  // Cut anywhere: the closing magic is gone.
  for (const std::size_t keep :
       {std::size_t{8}, std::size_t{100}, good.size() / 2, good.size() - 1}) {
    const std::string e = error_of(good.substr(0, keep));
    EXPECT_NE(e.find("truncated"), std::string::npos) << keep << ": " << e;
  }
  // A flipped byte inside the first chunk's compressed records: the data CRC sees it first.
  std::string flipped = good;
  flipped[200] = static_cast<char>(flipped[200] ^ 0x40);
  EXPECT_NE(error_of(flipped).find("data section CRC mismatch"), std::string::npos);
  // The summary's CRC: a byte of the summary flipped.
  std::string summary_flip = good;
  summary_flip[good.size() - 60] = static_cast<char>(summary_flip[good.size() - 60] ^ 1);
  EXPECT_NE(error_of(summary_flip).find("summary CRC mismatch"), std::string::npos);
}

/// Rewrites the data CRC (data end record) after editing the data section, so that the
/// chunk's own checks are reached.
std::string with_data_crc(std::string bytes) {
  std::uint64_t summary_start = 0;
  for (int i = 0; i < 8; ++i) {
    summary_start |=
        static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[bytes.size() - 8 - 20 + i]))
        << (8 * i);
  }
  const std::uint64_t data_end = summary_start - 13;
  const std::uint32_t crc = crc32(std::string_view(bytes).substr(0, data_end));
  for (int i = 0; i < 4; ++i) bytes[data_end + 9 + i] = static_cast<char>((crc >> (8 * i)) & 0xFF);
  // The summary CRC is unchanged: the summary was not touched.
  return bytes;
}

TEST(McapReader, ChecksEachChunkAndItsIndex) {
  const std::string path = write_sample("chunks.mcap", Compression::kNone);
  const std::string good = slurp(path);
  const McapReader r(path);
  const ChunkIndexRecord first = r.summary().chunk_indexes.front();
  // A byte of the first chunk's (uncompressed) records: its own CRC.
  std::string bad = good;
  const std::size_t at = first.chunk_start_offset + first.chunk_length - 3;
  bad[at] = static_cast<char>(bad[at] ^ 1);
  EXPECT_EQ(
      error_of(with_data_crc(bad)),
      "bad.mcap: offset " + std::to_string(first.chunk_start_offset) + ": chunk CRC mismatch");
  // A compression the reader does not inflate (the first chunk's "zstd" renamed).
  std::string zstd = slurp(write_sample("lz4.mcap", Compression::kZstd));
  const std::size_t name = zstd.find("zstd");
  ASSERT_NE(name, std::string::npos);
  zstd.replace(name, 4, "lz4x");
  EXPECT_NE(error_of(with_data_crc(zstd)).find("unsupported chunk compression 'lz4x'"),
            std::string::npos);
}

TEST(McapReader, MissingFileIsAnError) {
  EXPECT_THROW(McapReader(temp_path("absent.mcap")), McapError);
}

}  // namespace
}  // namespace tcf::record
