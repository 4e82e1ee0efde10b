// ArrivalGate: the condition triggers once arrivals weighing the armed count are noted, and
// drain hands over each arrival's index; a weighted reader (an agent host's batch) counts
// for several.
#include "common/dds/arrival_gate.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/dds/qos.hpp"
#include "common/dds/topic.hpp"
#include "common/dds/waitset.hpp"
#include "tests/dds_domains.hpp"

namespace tcf::dds {
namespace {

using namespace std::chrono_literals;

TEST(ArrivalGate, TriggersWhenTheArrivalsWeighTheArmedCount) {
  DdsOptions options;
  options.domain_id = tcf::test::domain::kDdsArrivalGate;
  Participant participant(options, "test_arrival_gate");
  Topic<tcf_msg_SimControl> topic_a(participant, "test/a"), topic_b(participant, "test/b");
  Writer<tcf_msg_SimControl> writer_a(participant, topic_a, qos::lockstep());
  Writer<tcf_msg_SimControl> writer_b(participant, topic_b, qos::lockstep());
  Reader<tcf_msg_SimControl> reader_a(participant, topic_a, qos::lockstep());
  Reader<tcf_msg_SimControl> reader_b(participant, topic_b, qos::lockstep());
  ArrivalGate gate(participant);
  gate.watch(reader_a.get(), 0);
  gate.watch(reader_b.get(), 1, 3);  // a sample of b stands for three
  WaitSet waitset(participant);
  waitset.attach(gate.condition());
  std::vector<int> arrived;

  gate.arm(3);
  tcf_msg_SimControl sample{};
  writer_a.write(sample);  // weighs 1 of 3: the condition stays down
  EXPECT_FALSE(waitset.wait(300ms));
  writer_b.write(sample);  // 4 of 3
  ASSERT_TRUE(waitset.wait(10s));
  gate.drain(&arrived);
  EXPECT_EQ(arrived, std::vector<int>({0, 1}));

  // After a drain the count starts again: two samples of a do not reach 3 ...
  writer_a.write(sample);
  writer_a.write(sample);
  gate.arm(3);
  EXPECT_FALSE(waitset.wait(300ms));
  // ... and arming at what has come already triggers at once.
  gate.arm(2);
  EXPECT_TRUE(waitset.wait(10s));
  gate.drain(&arrived);
  EXPECT_EQ(arrived, std::vector<int>({0, 0}));
}

}  // namespace
}  // namespace tcf::dds
