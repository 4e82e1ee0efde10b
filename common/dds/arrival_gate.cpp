#include "common/dds/arrival_gate.hpp"

#include <algorithm>
#include <limits>

#include "common/dds/error.hpp"

namespace tcf::dds {

ArrivalGate::ArrivalGate(const Participant& participant)
    : target_(std::numeric_limits<std::size_t>::max()) {
  const dds_entity_t guard = dds_create_guardcondition(participant.get());
  check(guard, "dds_create_guardcondition");
  guard_ = Entity(guard);
}

ArrivalGate::~ArrivalGate() {
  for (const auto& slot : slots_) dds_set_listener(slot->reader, nullptr);
}

void ArrivalGate::watch(dds_entity_t reader, int index, std::size_t weight) {
  slots_.push_back(std::make_unique<Slot>(Slot{this, index, reader, weight}));
  dds_listener_t* listener = dds_create_listener(slots_.back().get());
  dds_lset_data_available(listener, &ArrivalGate::on_data_available);
  const dds_return_t rc = dds_set_listener(reader, listener);
  dds_delete_listener(listener);  // the reader keeps a copy
  check(rc, "dds_set_listener");
}

void ArrivalGate::unwatch(dds_entity_t reader) {
  const auto it = std::find_if(slots_.begin(), slots_.end(),
                               [&](const auto& slot) { return slot->reader == reader; });
  if (it == slots_.end()) return;
  // dds_set_listener waits for a running callback to end, so none uses the slot after.
  check(dds_set_listener(reader, nullptr), "dds_set_listener");
  slots_.erase(it);
}

void ArrivalGate::on_data_available(dds_entity_t /*reader*/, void* arg) {
  const Slot* slot = static_cast<const Slot*>(arg);
  slot->gate->note(slot->index, slot->weight);
}

void ArrivalGate::note(int index, std::size_t weight) {
  const std::lock_guard<std::mutex> lock(mutex_);
  noted_.push_back(index);
  const std::size_t before = count_;
  count_ += weight;
  if (before < target_ && count_ >= target_) trigger_locked();
}

void ArrivalGate::trigger_locked() {
  check(dds_set_guardcondition(guard_.get(), true), "dds_set_guardcondition");
}

void ArrivalGate::arm(std::size_t count) {
  const std::lock_guard<std::mutex> lock(mutex_);
  target_ = count;
  if (count_ >= target_) trigger_locked();
}

void ArrivalGate::drain(std::vector<int>* arrived) {
  arrived->clear();
  const std::lock_guard<std::mutex> lock(mutex_);
  arrived->swap(noted_);  // both keep their capacity: no allocation once warmed up
  target_ = std::numeric_limits<std::size_t>::max();
  count_ = 0;
  bool was_set = false;
  check(dds_take_guardcondition(guard_.get(), &was_set), "dds_take_guardcondition");
}

}  // namespace tcf::dds
