#include "common/dds/matched.hpp"

#include <array>
#include <cstring>

namespace tcf::dds {

std::optional<dds_guid_t> writer_participant(dds_entity_t reader,
                                             dds_instance_handle_t publication) {
  dds_builtintopic_endpoint_t* data = dds_get_matched_publication_data(reader, publication);
  if (data == nullptr) return std::nullopt;
  const dds_guid_t participant = data->participant_key;
  dds_builtintopic_free_endpoint(data);
  return participant;
}

bool has_writer_of(dds_entity_t reader, const dds_guid_t& participant) {
  // A robot's command topic has one writer, two while a stray one is about: a few slots.
  std::array<dds_instance_handle_t, 8> handles{};
  const dds_return_t n = dds_get_matched_publications(reader, handles.data(), handles.size());
  for (dds_return_t i = 0; i < n && i < static_cast<dds_return_t>(handles.size()); ++i) {
    const auto found = writer_participant(reader, handles[static_cast<std::size_t>(i)]);
    if (found && std::memcmp(found->v, participant.v, sizeof(participant.v)) == 0) return true;
  }
  return false;
}

}  // namespace tcf::dds
