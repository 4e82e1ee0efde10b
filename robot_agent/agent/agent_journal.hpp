#pragma once
// The journal of an agent process (robot_agent --journal FILE): one record per robot and
// answered step (journal_record.hpp), appended before the step's answer is published, so a
// restarted process (--resume) replays its agents to exactly where they stood. One frame and
// one write() per step for the whole process (an agent host batches its robots' records);
// no fsync: the page cache outlives a killed process. The file: a header frame (format
// version, the process's robot ids), then the step frames (JournalCodec, each encoded
// against the ones before), each framed with its size and an FNV-1a checksum: a kill can cut
// only the last one short, which a resume drops (that step is answered again); anything else
// that does not hold is a bad journal.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/core/byte_codec.hpp"
#include "common/core/cpu_time.hpp"
#include "robot_agent/agent/journal_record.hpp"

namespace tcf::agent {

class AgentJournal {
 public:
  /// Opens `path` for the agents of `robot_ids` (ascending). Fresh (`resume` false): starts
  /// an empty journal. `resume`: reads and decodes every whole frame (their records: replay()),
  /// drops a torn last one and appends after them; a missing or empty file is a fresh start.
  /// Throws InputError naming the file and the reason: cannot open or write it, a journal of
  /// other robots or of format 1, a frame that is broken before the end or does not decode.
  AgentJournal(const std::filesystem::path& path, const std::vector<int>& robot_ids, bool resume);
  ~AgentJournal();
  AgentJournal(const AgentJournal&) = delete;
  AgentJournal& operator=(const AgentJournal&) = delete;

  /// How many records a resume read (0 for a fresh start).
  std::size_t record_count() const { return record_count_; }
  /// Decodes the records read at a resume again, frame by frame, and gives each to `each`
  /// in the order written (valid only during the call): a long mission's hundreds of
  /// thousands of records are never all in memory at once (each holds its neighbours in
  /// full). Throws InputError naming the file if one does not decode (it did when read).
  void replay(const std::function<void(const JournalRecord&)>& each) const;
  /// Every record read, in order (tests and benchmarks; an agent host replays instead).
  std::vector<JournalRecord> records() const;
  /// Wall time the resume took to read and check them (decoding each frame), s.
  double read_s() const { return read_s_; }
  /// Frees what was read once replayed.
  void forget_records() { read_bytes_ = {}, frames_ = {}; }

  /// Queues the record of one robot's step for the next flush(). It keeps references to
  /// the arguments (no copy per robot and step): they must stay unchanged until then.
  void add(int robot_id, const Observation& observation, const TaskSequence* adopted,
           bool frame_processed, const std::vector<perception::RawObservation>& seen,
           int poi_revision);
  /// Encodes what was queued as one frame and writes it in one write(); throws InputError
  /// naming the file on failure.
  void flush();

  const std::string& path() const { return path_; }
  /// Bytes in the file (after the resume's truncation, plus what was flushed since).
  std::uint64_t size_bytes() const { return size_bytes_; }

  /// What journaling cost this process so far (docs/benchmarks/restart.md).
  struct Cost {
    long writes = 0;           ///< flush() calls that wrote
    double encode_s = 0.0;     ///< wall time encoding the frames
    double write_s = 0.0;      ///< wall time in those writes
    double write_cpu_s = 0.0;  ///< this thread's CPU time in them (sampled: SampledCpuTime)
  };
  const Cost& cost() const { return cost_; }

 private:
  void read_existing(const std::vector<int>& robot_ids);
  void write_all(const std::string& bytes);

  std::string path_;
  int fd_ = -1;
  std::vector<int> robot_ids_;
  std::string read_bytes_;                                   // the file as a resume read it
  std::vector<std::pair<std::size_t, std::size_t>> frames_;  // its frames' payloads: at, size
  std::size_t record_count_ = 0;
  JournalCodec codec_;
  std::vector<JournalEntry> pending_;  // queued for the next frame
  ByteWriter payload_;                 // one frame, before framing
  ByteWriter out_;                     // the framed frame, as written
  std::uint64_t size_bytes_ = 0;
  double read_s_ = 0.0;
  Cost cost_;
  SampledCpuTime write_cpu_;
};

}  // namespace tcf::agent
