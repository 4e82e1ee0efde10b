#pragma once
// Which entries (robots, tasks) changed after a given state version, in time proportional
// to the changes rather than to the fleet: the web view sends only those (at 1000
// robots). Touching is amortised O(1); the log is compacted when it outgrows the entries.
#include <algorithm>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tcf::dash {

class ChangeIndex {
 public:
  /// Notes that entry `id` changed at state version `version` (non-decreasing over calls).
  void touch(int id, long version) {
    const auto [it, inserted] = at_.try_emplace(id, version);
    if (!inserted && it->second == version) return;  // already logged at this version
    it->second = version;
    log_.emplace_back(version, id);
    if (log_.size() > 4 * at_.size() + 64) compact();
  }

  /// Ids touched after `version`, each once, newest touch first.
  std::vector<int> since(long version) const {
    std::vector<int> out;
    for (auto it = log_.rbegin(); it != log_.rend() && it->first > version; ++it) {
      // Only an entry's latest touch counts: older log lines of the same id are skipped.
      if (at_.at(it->second) == it->first) out.push_back(it->second);
    }
    return out;
  }

 private:
  // Keeps one log line per id (its latest touch), in version order.
  void compact() {
    log_.clear();
    for (const auto& [id, version] : at_) log_.emplace_back(version, id);
    std::sort(log_.begin(), log_.end());
  }

  std::unordered_map<int, long> at_;       // id -> version of its latest touch
  std::vector<std::pair<long, int>> log_;  // (version, id), version non-decreasing
};

}  // namespace tcf::dash
