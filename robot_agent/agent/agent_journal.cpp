#include "robot_agent/agent/agent_journal.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "common/core/clock.hpp"
#include "common/core/cpu_time.hpp"
#include "common/core/error.hpp"

namespace tcf::agent {
namespace {
// The format's version is the magic's last character: "TCFAJRN2" (format 1, "TCFAJRN1",
// wrote each robot's record in full; a journal is read back only by the build that wrote it
// after a crash, but an old one is named as such rather than as garbage).
constexpr std::uint64_t kMagic = 0x324e524a41464354ULL;         // "TCFAJRN2"
constexpr std::uint64_t kMagicV1 = 0x314e524a41464354ULL;       // "TCFAJRN1"
constexpr std::size_t kFrameBytes = sizeof(std::uint64_t) * 2;  // size, checksum

// Frames `payload` onto `out`: its size, its checksum, the bytes.
void frame(ByteWriter& out, const std::string& payload) {
  out.put<std::uint64_t>(payload.size());
  out.put<std::uint64_t>(fnv1a64(payload));
  out.append(payload);
}

std::string header_payload(const std::vector<int>& robot_ids) {
  ByteWriter w;
  w.put(kMagic);
  w.put<std::uint64_t>(robot_ids.size());
  for (const int id : robot_ids) w.put<std::int32_t>(id);
  return w.bytes();
}
}  // namespace

AgentJournal::AgentJournal(const std::filesystem::path& path, const std::vector<int>& robot_ids,
                           bool resume)
    : path_(path.string()), robot_ids_(robot_ids), codec_(robot_ids) {
  std::error_code error;
  const bool exists = std::filesystem::exists(path, error);
  if (resume && exists && std::filesystem::file_size(path, error) > 0) {
    read_existing(robot_ids);  // sets size_bytes_ to the whole records' end
  } else {
    size_bytes_ = 0;
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(path_ + ": cannot open the agent journal");
  // A fresh journal starts empty; a resumed one loses a torn last record.
  if (::ftruncate(fd_, static_cast<off_t>(size_bytes_)) != 0 ||
      ::lseek(fd_, static_cast<off_t>(size_bytes_), SEEK_SET) < 0) {
    throw InputError(path_ + ": cannot truncate the agent journal");
  }
  if (size_bytes_ == 0) {
    ByteWriter header;
    frame(header, header_payload(robot_ids));
    write_all(header.bytes());
  }
}

AgentJournal::~AgentJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void AgentJournal::read_existing(const std::vector<int>& robot_ids) {
  const auto start = std::chrono::steady_clock::now();
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw InputError(path_ + ": cannot read the agent journal");
  // In one read (a character iterator takes seconds for the 80 MB of a host of 100 robots).
  std::string bytes(std::filesystem::file_size(path_), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) {
    throw InputError(path_ + ": cannot read the agent journal");
  }
  const std::string_view all(bytes);
  std::vector<JournalRecord> frame;  // one frame's records, reused: checked, then forgotten
  std::size_t at = 0;
  bool header = true;
  while (at < all.size()) {
    // Whatever is cut short or fails its checksum at the very end is the record a kill
    // interrupted: dropped. Anywhere else the journal is broken, and so is a header that
    // does not hold (it is written alone, before anything else happens).
    if (header && all.size() < kFrameBytes + header_payload(robot_ids).size()) {
      throw InputError(path_ + ": no whole header: not an agent journal");
    }
    if (all.size() - at < kFrameBytes) break;
    ByteReader frame_reader(all.substr(at, kFrameBytes));
    const auto size = frame_reader.get<std::uint64_t>();
    const auto checksum = frame_reader.get<std::uint64_t>();
    if (size > all.size() - at - kFrameBytes) {
      if (header)
        throw InputError(path_ + ": not an agent journal (header size " + std::to_string(size) +
                         ")");
      break;
    }
    const std::string_view payload = all.substr(at + kFrameBytes, size);
    const bool last = at + kFrameBytes + size == all.size();
    if (fnv1a64(payload) != checksum) {
      if (last && !header) break;
      throw InputError(fmt::format("{}: record at byte {}: checksum does not hold", path_, at));
    }
    if (header) {
      std::uint64_t magic = 0;
      if (payload.size() >= sizeof magic) std::memcpy(&magic, payload.data(), sizeof magic);
      if (magic == kMagicV1) {
        throw InputError(path_ +
                         ": an agent journal of format 1 (an older robot_agent); this "
                         "one reads format 2: start afresh without --resume");
      }
      if (payload != header_payload(robot_ids)) {
        throw InputError(
            fmt::format("{}: not the journal of robots [{}] (another process's, or not an agent "
                        "journal)",
                        path_, fmt::join(robot_ids, ",")));
      }
      header = false;
    } else {
      try {
        frame.clear();
        codec_.decode(payload, &frame);
      } catch (const std::exception& e) {
        throw InputError(fmt::format("{}: record at byte {}: {}", path_, at, e.what()));
      }
      frames_.emplace_back(at + kFrameBytes, size);
      record_count_ += frame.size();
    }
    at += kFrameBytes + size;
  }
  size_bytes_ = at;
  bytes.resize(at);
  read_bytes_ = std::move(bytes);
  read_s_ = seconds_since(start);
}

void AgentJournal::replay(const std::function<void(const JournalRecord&)>& each) const {
  JournalCodec codec(robot_ids_);  // from the start again: codec_ goes on from the end
  std::vector<JournalRecord> frame;
  for (const auto& [at, size] : frames_) {
    frame.clear();
    try {
      codec.decode(std::string_view(read_bytes_).substr(at, size), &frame);
    } catch (const std::exception& e) {
      throw InputError(fmt::format("{}: record at byte {}: {}", path_, at - kFrameBytes, e.what()));
    }
    for (const JournalRecord& r : frame) each(r);
  }
}

std::vector<JournalRecord> AgentJournal::records() const {
  std::vector<JournalRecord> all;
  all.reserve(record_count_);
  replay([&](const JournalRecord& r) { all.push_back(r); });
  return all;
}

void AgentJournal::add(int robot_id, const Observation& observation, const TaskSequence* adopted,
                       bool frame_processed, const std::vector<perception::RawObservation>& seen,
                       int poi_revision) {
  pending_.push_back({robot_id, &observation, adopted, frame_processed, &seen, poi_revision});
}

void AgentJournal::flush() {
  if (pending_.empty()) return;
  const auto start = std::chrono::steady_clock::now();
  payload_.clear();
  codec_.encode(payload_, pending_);
  out_.clear();
  frame(out_, payload_.bytes());
  pending_.clear();
  const auto encoded = std::chrono::steady_clock::now();
  write_cpu_.begin();
  write_all(out_.bytes());
  write_cpu_.end();
  cost_.write_cpu_s = write_cpu_.total_s();
  cost_.encode_s += std::chrono::duration<double>(encoded - start).count();
  cost_.write_s += seconds_since(encoded);
  ++cost_.writes;
}

void AgentJournal::write_all(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n <= 0) throw InputError(path_ + ": cannot write the agent journal");
    done += static_cast<std::size_t>(n);
  }
  size_bytes_ += bytes.size();
}

}  // namespace tcf::agent
