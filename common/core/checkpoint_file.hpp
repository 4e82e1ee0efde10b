#pragma once
// A process's checkpoint on disk, written often and cheaply, read back after a kill: two slot
// files <base>.0 and <base>.1, written in turn, each one header (magic, sequence number,
// size, checksum) and the payload. A SIGKILL can cut one write short, never both: load()
// returns the payload of the newest slot whose checksum holds. One pwrite per save, no
// fsync: the page cache outlives a killed process (a machine crash is not what it is for).
#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

#include "common/core/byte_codec.hpp"
#include "common/core/error.hpp"

namespace tcf {

class CheckpointFile {
 public:
  static constexpr std::uint64_t kMagic = 0x31504b4346435400ULL;  // "\0TCFCKP1"

  /// Opens (creates) both slot files; throws InputError naming the file when it cannot.
  explicit CheckpointFile(const std::filesystem::path& base) {
    for (int s = 0; s < 2; ++s) {
      paths_[s] = base.string() + "." + std::to_string(s);
      fds_[s] = ::open(paths_[s].c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fds_[s] < 0) throw InputError(paths_[s] + ": cannot open checkpoint file");
    }
  }
  ~CheckpointFile() {
    for (const int fd : fds_) {
      if (fd >= 0) ::close(fd);
    }
  }
  CheckpointFile(const CheckpointFile&) = delete;
  CheckpointFile& operator=(const CheckpointFile&) = delete;

  /// The newest complete payload, nullopt when neither slot holds one (no checkpoint yet).
  /// Continues the sequence from it, so the next save() overwrites the older slot.
  std::optional<std::string> load() { return load_where(0); }

  /// The payload saved with sequence number `sequence` (see sequence()), nullopt when
  /// neither slot holds it whole; continues the sequence from it.
  std::optional<std::string> load(std::uint64_t sequence) { return load_where(sequence); }

  /// Neither slot holds anything (never saved, or removed): load() returning nullopt then
  /// means no checkpoint, not a broken one.
  bool empty() const {
    std::error_code error;
    for (const auto& path : paths_) {
      if (std::filesystem::file_size(path, error) > 0 && !error) return false;
    }
    return true;
  }

  /// The sequence number of the last save() (or load()), 0 before any.
  std::uint64_t sequence() const { return sequence_; }

  /// Writes `payload` over the older slot; throws InputError naming the file on failure.
  void save(const std::string& payload) {
    ++sequence_;
    buffer_.clear();
    buffer_.put(kMagic);
    buffer_.put(sequence_);
    buffer_.put<std::uint64_t>(payload.size());
    buffer_.put(fnv1a64(payload));
    buffer_.append(payload);
    const std::string& out = buffer_.bytes();
    const int slot = static_cast<int>(sequence_ % 2);
    const ssize_t written = ::pwrite(fds_[slot], out.data(), out.size(), 0);
    if (written != static_cast<ssize_t>(out.size())) {
      throw InputError(paths_[slot] + ": cannot write checkpoint");
    }
  }

  /// Removes both slots (a fresh run must not resume an old one).
  void remove() {
    for (int s = 0; s < 2; ++s) {
      if (::ftruncate(fds_[s], 0) != 0) throw InputError(paths_[s] + ": cannot truncate");
    }
    sequence_ = 0;
  }

 private:
  // The newest complete slot, or with `wanted` > 0 the one of that sequence number.
  std::optional<std::string> load_where(std::uint64_t wanted) {
    std::optional<std::string> best;
    std::uint64_t best_sequence = 0;
    for (int s = 0; s < 2; ++s) {
      std::ifstream in(paths_[s], std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), {});
      if (bytes.size() < kHeaderBytes) continue;
      ByteReader header(std::string_view(bytes).substr(0, kHeaderBytes));
      const auto magic = header.get<std::uint64_t>();
      const auto sequence = header.get<std::uint64_t>();
      const auto size = header.get<std::uint64_t>();
      const auto checksum = header.get<std::uint64_t>();
      if (magic != kMagic || size > bytes.size() - kHeaderBytes) continue;
      if (wanted > 0 ? sequence != wanted : (best && sequence <= best_sequence)) continue;
      const std::string_view payload = std::string_view(bytes).substr(kHeaderBytes, size);
      if (fnv1a64(payload) != checksum) continue;
      best = std::string(payload);
      best_sequence = sequence;
    }
    if (best) sequence_ = best_sequence;
    return best;
  }

  static constexpr std::size_t kHeaderBytes = 4 * sizeof(std::uint64_t);
  std::array<std::string, 2> paths_;
  std::array<int, 2> fds_{-1, -1};
  std::uint64_t sequence_ = 0;
  ByteWriter buffer_;
};

}  // namespace tcf
