#pragma once
// The IDL-generated message types and their topic descriptors. MessageTraits<T> maps a
// generated C type to the descriptor Cyclone needs to create its topic.
#include <dds/dds.h>

#include "idl/fleet.h"
#include "idl/geometry.h"
#include "idl/mission.h"
#include "idl/perception.h"
#include "idl/sim.h"

namespace tcf::dds {

template <class T>
struct MessageTraits;

#define TCF_DDS_MESSAGE(type)                                                  \
  template <>                                                                  \
  struct MessageTraits<type> {                                                 \
    static const dds_topic_descriptor_t* descriptor() { return &type##_desc; } \
  };

TCF_DDS_MESSAGE(tcf_msg_RobotAnnounce)
TCF_DDS_MESSAGE(tcf_msg_RobotState)
TCF_DDS_MESSAGE(tcf_msg_RobotPath)
TCF_DDS_MESSAGE(tcf_msg_TaskSequence)
TCF_DDS_MESSAGE(tcf_msg_TaskStatus)
TCF_DDS_MESSAGE(tcf_msg_MissionStatus)
TCF_DDS_MESSAGE(tcf_msg_VelocityCommand)
TCF_DDS_MESSAGE(tcf_msg_TruthSnapshot)
TCF_DDS_MESSAGE(tcf_msg_LocalTruth)
TCF_DDS_MESSAGE(tcf_msg_AgentHostHello)
TCF_DDS_MESSAGE(tcf_msg_HostTruth)
TCF_DDS_MESSAGE(tcf_msg_HostCommands)
TCF_DDS_MESSAGE(tcf_msg_CameraFrame)
TCF_DDS_MESSAGE(tcf_msg_PoiEstimate)
TCF_DDS_MESSAGE(tcf_msg_PoiDetections)
TCF_DDS_MESSAGE(tcf_msg_SimControl)
TCF_DDS_MESSAGE(tcf_msg_TaskRequest)
TCF_DDS_MESSAGE(tcf_msg_TaskRequestReply)
TCF_DDS_MESSAGE(tcf_msg_MissionReplan)

#undef TCF_DDS_MESSAGE

}  // namespace tcf::dds
