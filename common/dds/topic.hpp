#pragma once
// Typed topic, reader and writer over the Cyclone C API. Samples are the IDL-generated C
// structs; readers lend them to a callback (no copies), writers serialise the struct given.
#include <dds/dds.h>

#include <array>
#include <string>
#include <type_traits>

#include "common/dds/entity.hpp"
#include "common/dds/error.hpp"
#include "common/dds/messages.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"

namespace tcf::dds {

template <class T>
class Topic {
 public:
  Topic(const Participant& participant, const std::string& name) : name_(name) {
    const dds_entity_t topic = dds_create_topic(participant.get(), MessageTraits<T>::descriptor(),
                                                name.c_str(), nullptr, nullptr);
    check(topic, ("dds_create_topic " + name).c_str());
    topic_ = Entity(topic);
  }
  dds_entity_t get() const { return topic_.get(); }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Entity topic_;
};

template <class T>
class Writer {
 public:
  Writer(const Participant& participant, const Topic<T>& topic, const Qos& qos)
      : topic_name_(topic.name()) {
    const dds_entity_t writer =
        dds_create_writer(participant.get(), topic.get(), qos.get(), nullptr);
    check(writer, ("dds_create_writer " + topic_name_).c_str());
    writer_ = Entity(writer);
  }

  void write(const T& sample) const {
    check(dds_write(writer_.get(), &sample), ("dds_write " + topic_name_).c_str());
  }

  /// Readers currently matched with this writer.
  int matched_readers() const {
    dds_publication_matched_status_t status{};
    check(dds_get_publication_matched_status(writer_.get(), &status),
          "dds_get_publication_matched_status");
    return static_cast<int>(status.current_count);
  }

  dds_entity_t get() const { return writer_.get(); }
  const std::string& topic_name() const { return topic_name_; }

 private:
  std::string topic_name_;
  Entity writer_;
};

namespace detail {
// Returns a dds_take loan when it goes out of scope.
struct LoanGuard {
  LoanGuard(dds_entity_t r, void** s, dds_return_t n) : reader(r), samples(s), count(n) {}
  dds_entity_t reader;
  void** samples;
  dds_return_t count;
  LoanGuard(const LoanGuard&) = delete;
  LoanGuard& operator=(const LoanGuard&) = delete;
  ~LoanGuard() {
    if (count > 0) dds_return_loan(reader, samples, count);
  }
};
}  // namespace detail

template <class T>
class Reader {
 public:
  /// `qos` is the topic's preset; the reader keeps a deeper history (reader_qos).
  Reader(const Participant& participant, const Topic<T>& topic, const Qos& qos)
      : topic_name_(topic.name()) {
    const Qos deep = reader_qos(qos);
    const dds_entity_t reader =
        dds_create_reader(participant.get(), topic.get(), deep.get(), nullptr);
    check(reader, ("dds_create_reader " + topic_name_).c_str());
    reader_ = Entity(reader);
    const dds_entity_t condition = dds_create_readcondition(
        reader, DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE);
    check(condition, "dds_create_readcondition");
    data_available_ = condition;  // owned by the reader, deleted with it
  }

  /// Like take_each, but also hands over the instances that lost every writer (their
  /// liveliness ended or they were unregistered): lost(key) with the instance's key fields.
  template <class F, class L>
  int take_each_noting_lost(F&& fn, L&& lost) {
    constexpr int kBatch = 16;
    int valid = 0;
    for (;;) {
      std::array<void*, kBatch> samples{};
      std::array<dds_sample_info_t, kBatch> infos{};
      const dds_return_t n = dds_take(reader_.get(), samples.data(), infos.data(), kBatch, kBatch);
      check(n, ("dds_take " + topic_name_).c_str());
      {
        // The loan goes back also when fn throws.
        const detail::LoanGuard loan{reader_.get(), samples.data(), n};
        for (int i = 0; i < n; ++i) {
          if (infos[i].valid_data) {
            ++valid;
            if constexpr (std::is_invocable_v<F, const T&, const dds_sample_info_t&>) {
              fn(*static_cast<const T*>(samples[i]), infos[i]);
            } else {
              fn(*static_cast<const T*>(samples[i]));
            }
          } else if (infos[i].instance_state == DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE) {
            T key{};
            if (dds_instance_get_key(reader_.get(), infos[i].instance_handle, &key) == 0) {
              lost(key);
            }
          }
        }
      }
      if (n < kBatch) return valid;
    }
  }

  /// Takes every available sample and calls fn(const T&) for each valid one, oldest first
  /// (or fn(const T&, const dds_sample_info_t&), e.g. for the writer's publication_handle).
  /// The sample is lent: copy what outlives the call. Returns how many were valid.
  template <class F>
  int take_each(F&& fn) {
    return take_each_noting_lost(std::forward<F>(fn), [](const T&) {});
  }

  /// Writers currently matched with this reader.
  int matched_writers() const {
    dds_subscription_matched_status_t status{};
    check(dds_get_subscription_matched_status(reader_.get(), &status),
          "dds_get_subscription_matched_status");
    return static_cast<int>(status.current_count);
  }

  /// Condition that triggers while unread samples are present (for a WaitSet).
  dds_entity_t data_available() const { return data_available_; }
  dds_entity_t get() const { return reader_.get(); }
  const std::string& topic_name() const { return topic_name_; }

 private:
  std::string topic_name_;
  Entity reader_;
  dds_entity_t data_available_ = 0;
};

}  // namespace tcf::dds
