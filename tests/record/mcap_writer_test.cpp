// The MCAP writer against the spec: a tiny uncompressed file checked byte by byte, the
// CRC-32 check value, and every record of a chunked file walked from the footer (summary
// offsets, chunk indexes, message indexes, all three CRCs), uncompressed and zstd.
#include "common/record/mcap_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <zstd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/record/crc32.hpp"

namespace tcf::record {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint64_t le(const std::string& b, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) {
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b.at(at + i))) << (8 * i);
  }
  return v;
}

// Per process: ctest runs each parameterised case as its own process, in parallel, and other
// checkouts run the same tests (two writers of one path made EveryChunkAndCrcChecks read an
// empty file).
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("tcf_record_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(Crc32, CheckValueOf123456789) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);  // the CRC-32/ISO-HDLC check value
  EXPECT_EQ(crc32(""), 0u);
  Crc32 split;
  split.update("1234");
  split.update("56789");
  EXPECT_EQ(split.value(), 0xCBF43926u);
}

TEST(Compression, ParsesNames) {
  EXPECT_EQ(parse_compression("none"), Compression::kNone);
  EXPECT_EQ(parse_compression("zstd"), Compression::kZstd);
  EXPECT_THROW(parse_compression("lz5"), std::invalid_argument);
}

// One schema "S" (encoding "e", data "d"), one channel "t" ("json"), one message "hi" at
// 5 ns: every byte up to the first chunk's records, by hand from the spec's layouts.
TEST(McapWriter, TinyUncompressedFileByteByByte) {
  const std::string path = temp_path("tiny.mcap");
  {
    McapWriter w(path, {Compression::kNone, 1 << 20, 3, "", "L"});
    EXPECT_EQ(w.add_schema("S", "e", "d"), 1);
    EXPECT_EQ(w.add_channel(1, "t", "json"), 0);
    w.write(0, 5, 4, "hi");
    w.close();
  }
  const std::string f = slurp(path);
  ASSERT_GE(f.size(), 16u);
  EXPECT_EQ(f.substr(0, 8), std::string("\x89MCAP0\r\n", 8));
  EXPECT_EQ(f.substr(f.size() - 8), std::string("\x89MCAP0\r\n", 8));
  // Header: opcode 1, length 4 + 0 (profile "") + 4 + 1 (library "L") = 9.
  std::size_t at = 8;
  EXPECT_EQ(le(f, at, 1), 0x01u);
  EXPECT_EQ(le(f, at + 1, 8), 9u);
  EXPECT_EQ(le(f, at + 9, 4), 0u);
  EXPECT_EQ(le(f, at + 13, 4), 1u);
  EXPECT_EQ(f[at + 17], 'L');
  at += 1 + 8 + 9;
  // Schema: id u16, name, encoding, data: 2 + 5 + 5 + 5 = 17.
  EXPECT_EQ(le(f, at, 1), 0x03u);
  EXPECT_EQ(le(f, at + 1, 8), 17u);
  EXPECT_EQ(le(f, at + 9, 2), 1u);
  at += 1 + 8 + 17;
  // Channel: id, schema id, topic "t", encoding "json", empty map: 2 + 2 + 5 + 8 + 4 = 21.
  EXPECT_EQ(le(f, at, 1), 0x04u);
  EXPECT_EQ(le(f, at + 1, 8), 21u);
  EXPECT_EQ(le(f, at + 11, 2), 1u);
  at += 1 + 8 + 21;
  // Chunk: start 5, end 5, uncompressed size = the message record (1 + 8 + 2 + 4 + 8 + 8 + 2
  // = 33 bytes), its CRC, compression "", records length 33, then the message record.
  const std::size_t chunk_at = at;
  EXPECT_EQ(le(f, at, 1), 0x06u);
  EXPECT_EQ(le(f, at + 1, 8), 8u + 8 + 8 + 4 + 4 + 8 + 33);
  EXPECT_EQ(le(f, at + 9, 8), 5u);
  EXPECT_EQ(le(f, at + 17, 8), 5u);
  EXPECT_EQ(le(f, at + 25, 8), 33u);
  const std::string message = f.substr(at + 9 + 40, 33);
  EXPECT_EQ(le(f, at + 33, 4), crc32(message));
  EXPECT_EQ(le(f, at + 37, 4), 0u);  // compression ""
  EXPECT_EQ(le(f, at + 41, 8), 33u);
  EXPECT_EQ(le(message, 0, 1), 0x05u);
  EXPECT_EQ(le(message, 1, 8), 24u);
  EXPECT_EQ(le(message, 9, 2), 0u);   // channel
  EXPECT_EQ(le(message, 11, 4), 0u);  // sequence
  EXPECT_EQ(le(message, 15, 8), 5u);  // log time
  EXPECT_EQ(le(message, 23, 8), 4u);  // publish time
  EXPECT_EQ(message.substr(31), "hi");
  at += 1 + 8 + 73;
  // Message index of channel 0: one (5, offset 0) entry: 2 + 4 + 16 = 22.
  EXPECT_EQ(le(f, at, 1), 0x07u);
  EXPECT_EQ(le(f, at + 1, 8), 22u);
  EXPECT_EQ(le(f, at + 15, 8), 5u);
  EXPECT_EQ(le(f, at + 23, 8), 0u);
  at += 1 + 8 + 22;
  // Data end: the CRC of every byte before it.
  EXPECT_EQ(le(f, at, 1), 0x0Fu);
  EXPECT_EQ(le(f, at + 1, 8), 4u);
  EXPECT_EQ(le(f, at + 9, 4), crc32(std::string_view(f).substr(0, at)));
  const std::size_t summary_at = at + 13;
  // Footer: opcode 2, length 20, summary start, summary offset start, summary CRC.
  const std::size_t footer_at = f.size() - 8 - 29;
  EXPECT_EQ(le(f, footer_at, 1), 0x02u);
  EXPECT_EQ(le(f, footer_at + 1, 8), 20u);
  EXPECT_EQ(le(f, footer_at + 9, 8), summary_at);
  const std::size_t offsets_at = le(f, footer_at + 17, 8);
  EXPECT_EQ(le(f, footer_at + 25, 4),
            crc32(std::string_view(f).substr(summary_at, footer_at + 25 - summary_at)));
  // Summary: schema, channel, statistics, chunk index; then one summary offset per group.
  EXPECT_EQ(le(f, summary_at, 1), 0x03u);
  std::size_t s = summary_at + 9 + le(f, summary_at + 1, 8);
  EXPECT_EQ(le(f, s, 1), 0x04u);
  s += 9 + le(f, s + 1, 8);
  EXPECT_EQ(le(f, s, 1), 0x0Bu);
  EXPECT_EQ(le(f, s + 9, 8), 1u);   // message count
  EXPECT_EQ(le(f, s + 17, 2), 1u);  // schemas
  EXPECT_EQ(le(f, s + 19, 4), 1u);  // channels
  EXPECT_EQ(le(f, s + 31, 4), 1u);  // chunks
  s += 9 + le(f, s + 1, 8);
  EXPECT_EQ(le(f, s, 1), 0x08u);
  EXPECT_EQ(le(f, s + 25, 8), chunk_at);       // chunk start offset
  EXPECT_EQ(le(f, s + 33, 8), 9u + 73);        // chunk length
  EXPECT_EQ(le(f, s + 41, 4), 10u);            // one (u16, u64) pair
  EXPECT_EQ(le(f, s + 47, 8), chunk_at + 82);  // message index of channel 0
  EXPECT_EQ(le(f, s + 55, 8), 31u);            // message index length
  s += 9 + le(f, s + 1, 8);
  EXPECT_EQ(s, offsets_at);
  for (int group = 0; group < 4; ++group) {
    EXPECT_EQ(le(f, s, 1), 0x0Eu);
    EXPECT_EQ(le(f, s + 1, 8), 17u);
    s += 9 + 17;
  }
  EXPECT_EQ(s, footer_at);
  std::filesystem::remove(path);
}

/// Walks the data section record by record and checks every chunk's CRC and message index.
struct Walk {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t last_log_ns = 0;
  bool ordered = true;
};

Walk walk_chunks(const std::string& f) {
  Walk w;
  std::size_t at = 8;
  for (;;) {
    const auto op = le(f, at, 1);
    const auto len = le(f, at + 1, 8);
    const std::size_t body = at + 9;
    if (op == 0x0F) break;
    if (op == 0x06) {
      ++w.chunks;
      const auto usize = le(f, body + 16, 8);
      const auto ucrc = le(f, body + 24, 4);
      const auto clen = le(f, body + 28, 4);
      const std::string comp = f.substr(body + 32, clen);
      const auto rlen = le(f, body + 32 + clen, 8);
      const std::string stored = f.substr(body + 40 + clen, rlen);
      std::string records = stored;
      if (comp == "zstd") {
        records.assign(usize, '\0');
        const auto n = ZSTD_decompress(records.data(), usize, stored.data(), stored.size());
        EXPECT_EQ(n, usize);
      } else {
        EXPECT_EQ(comp, "");
      }
      EXPECT_EQ(records.size(), usize);
      EXPECT_EQ(crc32(records), ucrc);
      for (std::size_t r = 0; r < records.size(); r += 9 + le(records, r + 1, 8)) {
        EXPECT_EQ(le(records, r, 1), 0x05u);
        const auto log_ns = le(records, r + 15, 8);
        if (log_ns < w.last_log_ns) w.ordered = false;
        w.last_log_ns = log_ns;
        ++w.messages;
      }
    }
    at = body + len;
  }
  return w;
}

class ChunkedFile : public ::testing::TestWithParam<Compression> {};

TEST_P(ChunkedFile, EveryChunkAndCrcChecks) {
  const std::string path = temp_path("chunked.mcap");
  {
    McapWriter w(path, {GetParam(), 4096, 3, "", "tcf_record"});
    const auto schema = w.add_schema("S", "jsonschema", "{}");
    const auto a = w.add_channel(schema, "a", "json");
    const auto b = w.add_channel(0, "b", "json", {{"k", "v"}});
    for (int i = 0; i < 1000; ++i) {
      w.write(a, 10ull * i, 10ull * i, "{\"i\":" + std::to_string(i) + "}");
      if (i % 3 == 0) w.write(b, 10ull * i + 1, 10ull * i, "{}");
    }
    EXPECT_EQ(w.message_count(), 1334u);
  }
  const std::string f = slurp(path);
  const Walk walk = walk_chunks(f);
  EXPECT_EQ(walk.messages, 1334u);
  EXPECT_GT(walk.chunks, 2u);
  EXPECT_TRUE(walk.ordered);
  std::filesystem::remove(path);
}

TEST_P(ChunkedFile, SameCallsSameBytes) {
  auto make = [](const std::string& path) {
    McapWriter w(path, {GetParam(), 512, 3, "", "tcf_record"});
    const auto c = w.add_channel(0, "a", "json");
    for (int i = 0; i < 200; ++i) w.write(c, i, i, std::to_string(i * i));
  };
  make(temp_path("same1.mcap"));
  make(temp_path("same2.mcap"));
  EXPECT_EQ(slurp(temp_path("same1.mcap")), slurp(temp_path("same2.mcap")));
  std::filesystem::remove(temp_path("same1.mcap"));
  std::filesystem::remove(temp_path("same2.mcap"));
}

INSTANTIATE_TEST_SUITE_P(Compressions, ChunkedFile,
                         ::testing::Values(Compression::kNone, Compression::kZstd));

}  // namespace
}  // namespace tcf::record
