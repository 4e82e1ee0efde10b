#include "common/dds/waitset.hpp"

#include <algorithm>
#include <array>

#include "common/dds/error.hpp"
#include "common/dds/shutdown.hpp"

namespace tcf::dds {

WaitSet::WaitSet(const Participant& participant) {
  const dds_entity_t waitset = dds_create_waitset(participant.get());
  check(waitset, "dds_create_waitset");
  waitset_ = Entity(waitset);
}

void WaitSet::attach(dds_entity_t condition) { attach(condition, condition); }

void WaitSet::attach(dds_entity_t condition, dds_attach_t arg) {
  check(dds_waitset_attach(waitset_.get(), condition, arg), "dds_waitset_attach");
  ++attached_;
}

void WaitSet::detach(dds_entity_t condition) {
  check(dds_waitset_detach(waitset_.get(), condition), "dds_waitset_detach");
  --attached_;
}

bool WaitSet::wait(std::chrono::duration<double> timeout, std::vector<dds_attach_t>* triggered) {
  if (triggered != nullptr) triggered->clear();
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
  constexpr auto kSlice = std::chrono::milliseconds(100);
  for (;;) {
    if (stop_requested()) return false;
    const auto now = Clock::now();
    if (now >= deadline) return false;
    const auto slice = std::min<Clock::duration>(deadline - now, kSlice);
    const dds_duration_t slice_ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(slice).count();
    dds_return_t n = 0;
    if (triggered != nullptr) {
      // Cyclone fills at most the size given and returns how many triggered in all.
      triggered->resize(std::max<std::size_t>(attached_, 1));
      n = dds_waitset_wait(waitset_.get(), triggered->data(), triggered->size(), slice_ns);
      check(n, "dds_waitset_wait");
      triggered->resize(std::min(static_cast<std::size_t>(std::max(n, 0)), triggered->size()));
    } else {
      std::array<dds_attach_t, 8> args{};
      n = dds_waitset_wait(waitset_.get(), args.data(), args.size(), slice_ns);
      check(n, "dds_waitset_wait");
    }
    if (n > 0) return true;
  }
}

}  // namespace tcf::dds
