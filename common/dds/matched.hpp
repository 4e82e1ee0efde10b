#pragma once
// Which participant a matched remote writer belongs to: lets a process check that two
// writers live in one process (the sim accepts an agent host's claim to robots only from the
// participant that writes those robots' own r<i>/cmd_vel).
#include <dds/dds.h>

#include <optional>

namespace tcf::dds {

/// The participant of writer `publication` matched by `reader` (a sample's
/// publication_handle); nullopt when it is not matched (any more).
std::optional<dds_guid_t> writer_participant(dds_entity_t reader,
                                             dds_instance_handle_t publication);

/// Whether a writer of participant `participant` is matched by `reader`.
bool has_writer_of(dds_entity_t reader, const dds_guid_t& participant);

}  // namespace tcf::dds
