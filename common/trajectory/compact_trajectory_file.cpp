#include "common/trajectory/compact_trajectory_file.hpp"

#include <zstd.h>

#include <cmath>
#include <cstring>

#include "common/core/error.hpp"

namespace tcf::trajectory {
namespace {
constexpr char kMagic[8] = {'T', 'C', 'F', 'T', 'R', 'A', 'J', '1'};
constexpr int kZstdLevel = 3;  // deterministic for a given libzstd; fast enough per step
// A record is at most this large (a step of 50000 robots with their done lists fits).
constexpr std::uint32_t kMaxRecordBytes = 256u << 20;
}  // namespace

struct CompactTrajectoryWriter::ZstdContext {
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  ~ZstdContext() { ZSTD_freeCCtx(cctx); }
};

CompactTrajectoryWriter::CompactTrajectoryWriter(const std::filesystem::path& path, double dt_s)
    : encoder_(dt_s), zstd_(std::make_unique<ZstdContext>()) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw InputError(path.string() + ": cannot create trajectory log");
  std::fwrite(kMagic, 1, sizeof kMagic, file_);
  std::fwrite(&dt_s, sizeof dt_s, 1, file_);
  bytes_ = sizeof kMagic + sizeof dt_s;
}

CompactTrajectoryWriter::CompactTrajectoryWriter(const std::filesystem::path& path, double dt_s,
                                                 std::uint64_t resume_bytes)
    : encoder_(dt_s), zstd_(std::make_unique<ZstdContext>()) {
  {
    CompactTrajectoryReader reader(path);
    if (reader.dt_s() != dt_s) {
      throw InputError(path.string() + ": cannot resume: written with dt " +
                       std::to_string(reader.dt_s()) + " s, not " + std::to_string(dt_s));
    }
    StepRecord step;
    bool any = false;
    while (reader.offset() < resume_bytes && reader.next(step)) any = true;
    if (reader.offset() != resume_bytes) {
      throw InputError(path.string() + ": cannot resume: no step record ends at byte " +
                       std::to_string(resume_bytes));
    }
    if (any) encoder_.prime(step);
  }
  // What came after the checkpoint is written again, the same, by the resumed steps.
  std::error_code error;
  std::filesystem::resize_file(path, resume_bytes, error);
  if (error) throw InputError(path.string() + ": cannot truncate: " + error.message());
  file_ = std::fopen(path.c_str(), "ab");
  if (file_ == nullptr) throw InputError(path.string() + ": cannot open trajectory log");
  bytes_ = resume_bytes;
}

CompactTrajectoryWriter::~CompactTrajectoryWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CompactTrajectoryWriter::write(const StepRecord& step) {
  const std::string record = encoder_.encode(step);
  compressed_.resize(ZSTD_compressBound(record.size()));
  const std::size_t size = ZSTD_compressCCtx(zstd_->cctx, compressed_.data(), compressed_.size(),
                                             record.data(), record.size(), kZstdLevel);
  if (ZSTD_isError(size)) throw std::runtime_error(ZSTD_getErrorName(size));
  const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(record.size()),
                                  static_cast<std::uint32_t>(size)};
  std::fwrite(sizes, sizeof sizes, 1, file_);
  std::fwrite(compressed_.data(), 1, size, file_);
  bytes_ += sizeof sizes + size;
}

void CompactTrajectoryWriter::flush() { std::fflush(file_); }

CompactTrajectoryReader::CompactTrajectoryReader(const std::filesystem::path& path)
    : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw InputError(path.string() + ": cannot open");
  char magic[sizeof kMagic];
  if (!in_.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) {
    throw InputError(path.string() + ": not a TCF compact trajectory (no TCFTRAJ1 header)");
  }
  if (!in_.read(reinterpret_cast<char*>(&dt_s_), sizeof dt_s_) || !(dt_s_ > 0) ||
      !std::isfinite(dt_s_)) {
    throw InputError(path.string() + ": header: dt is missing or not > 0");
  }
  decoder_ = std::make_unique<StepDecoder>(dt_s_);
  offset_ = sizeof kMagic + sizeof dt_s_;
}

bool CompactTrajectoryReader::next(StepRecord& step) {
  std::uint32_t sizes[2];
  in_.read(reinterpret_cast<char*>(sizes), sizeof sizes);
  if (in_.gcount() == 0 && in_.eof()) return false;
  const std::string where = path_.string() + ": step record " + std::to_string(records_ + 1);
  if (in_.gcount() != sizeof sizes) throw InputError(where + ": cut short in its sizes");
  if (sizes[0] > kMaxRecordBytes || sizes[1] > ZSTD_compressBound(sizes[0])) {
    throw InputError(where + ": sizes out of range");
  }
  std::string compressed(sizes[1], '\0');
  if (!in_.read(compressed.data(), sizes[1])) throw InputError(where + ": cut short");
  std::string record(sizes[0], '\0');
  const std::size_t size =
      ZSTD_decompress(record.data(), record.size(), compressed.data(), compressed.size());
  if (ZSTD_isError(size) || size != sizes[0]) throw InputError(where + ": bad zstd frame");
  try {
    step = decoder_->decode(record);
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  ++records_;
  offset_ += sizeof sizes + sizes[1];
  return true;
}

}  // namespace tcf::trajectory
