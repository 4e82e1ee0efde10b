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

void WaitSet::attach(dds_entity_t condition) {
  check(dds_waitset_attach(waitset_.get(), condition, condition), "dds_waitset_attach");
}

bool WaitSet::wait(std::chrono::duration<double> timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout);
  constexpr auto kSlice = std::chrono::milliseconds(100);
  for (;;) {
    if (stop_requested()) return false;
    const auto now = Clock::now();
    if (now >= deadline) return false;
    const auto slice = std::min<Clock::duration>(deadline - now, kSlice);
    std::array<dds_attach_t, 8> triggered{};
    const dds_return_t n =
        dds_waitset_wait(waitset_.get(), triggered.data(), triggered.size(),
                         std::chrono::duration_cast<std::chrono::nanoseconds>(slice).count());
    check(n, "dds_waitset_wait");
    if (n > 0) return true;
  }
}

}  // namespace tcf::dds
