#pragma once
// trajectory.tcft: the compact trajectory log. Layout (little-endian):
//   "TCFTRAJ1", f64 dt_s, then per step: u32 record size, u32 compressed size, the record
//   (trajectory_codec.hpp) compressed with zstd as one frame.
// Each record is a frame of its own, so a file cut short loses only its last step.
// `tcf trajectory cat` prints the JSON lines, byte for byte those of trajectory.jsonl.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "common/trajectory/trajectory_codec.hpp"

namespace tcf::trajectory {

class CompactTrajectoryWriter {
 public:
  /// Creates (truncates) the file; throws tcf::InputError naming it if that fails.
  CompactTrajectoryWriter(const std::filesystem::path& path, double dt_s);
  /// Resumes a file a killed sim wrote: keeps its first `resume_bytes` bytes, which must end
  /// at a record (the sim's checkpoint counts them), and appends after them, predicting from
  /// the last record kept. Throws tcf::InputError naming the file when they do not, when it
  /// was written with another dt or is damaged before that byte.
  CompactTrajectoryWriter(const std::filesystem::path& path, double dt_s,
                          std::uint64_t resume_bytes);
  ~CompactTrajectoryWriter();
  CompactTrajectoryWriter(const CompactTrajectoryWriter&) = delete;
  CompactTrajectoryWriter& operator=(const CompactTrajectoryWriter&) = delete;

  void write(const StepRecord& step);
  void flush();
  /// Bytes written to the file so far, the header included.
  std::uint64_t bytes() const { return bytes_; }

 private:
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
  StepEncoder encoder_;
  std::string compressed_;
  struct ZstdContext;
  std::unique_ptr<ZstdContext> zstd_;
};

class CompactTrajectoryReader {
 public:
  /// Opens and checks the header; throws tcf::InputError "<path>: <reason>".
  explicit CompactTrajectoryReader(const std::filesystem::path& path);
  /// The next step into `step`; false at the end of the file. Throws tcf::InputError
  /// "<path>: step record <k>: <reason>" for a malformed record.
  bool next(StepRecord& step);
  double dt_s() const { return dt_s_; }
  /// Bytes read so far: the end of the last record read (or of the header).
  std::uint64_t offset() const { return offset_; }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  double dt_s_ = 0;
  std::unique_ptr<StepDecoder> decoder_;
  long records_ = 0;
  std::uint64_t offset_ = 0;
};

}  // namespace tcf::trajectory
