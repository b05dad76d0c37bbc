#include "tf/dds/matched.hpp"

#include <algorithm>
#include <cstring>

#include "tf/dds/error.hpp"

namespace tf::dds {
namespace {
bool same(const dds_guid_t& a, const dds_guid_t& b) { return std::memcmp(a.v, b.v, sizeof a.v) == 0; }
}  // namespace

std::vector<dds_guid_t> matched_participants(dds_entity_t endpoint) {
  dds_instance_handle_t handles[64];
  // A writer has matched subscriptions; a reader answers ILLEGAL_OPERATION and has
  // matched publications instead (0.10.2 has no public way to ask an entity's kind).
  bool is_writer = true;
  dds_return_t n = dds_get_matched_subscriptions(endpoint, handles, 64);
  if (n == DDS_RETCODE_ILLEGAL_OPERATION) {
    is_writer = false;
    n = dds_get_matched_publications(endpoint, handles, 64);
  }
  check(n, "listing matched endpoints");
  std::vector<dds_guid_t> out;
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, 64); ++i) {
    dds_builtintopic_endpoint_t* data = is_writer ? dds_get_matched_subscription_data(endpoint, handles[i])
                                                  : dds_get_matched_publication_data(endpoint, handles[i]);
    if (data == nullptr) continue;  // went away meanwhile
    const dds_guid_t p = data->participant_key;
    dds_builtintopic_free_endpoint(data);
    if (std::none_of(out.begin(), out.end(), [&](const dds_guid_t& g) { return same(g, p); })) out.push_back(p);
  }
  return out;
}

std::optional<dds_guid_t> publishing_participant(dds_entity_t reader, dds_instance_handle_t publication_handle) {
  dds_builtintopic_endpoint_t* data = dds_get_matched_publication_data(reader, publication_handle);
  if (data == nullptr) return std::nullopt;
  const dds_guid_t p = data->participant_key;
  dds_builtintopic_free_endpoint(data);
  return p;
}

std::uint32_t publications_matched_total(dds_entity_t reader) {
  dds_subscription_matched_status_t matched{};
  return dds_get_subscription_matched_status(reader, &matched) < 0 ? 0 : matched.total_count;
}

std::size_t matched_publications(dds_entity_t reader, std::span<dds_instance_handle_t> out) {
  const dds_return_t n = check(dds_get_matched_publications(reader, out.data(), out.size()), "listing matched writers");
  return std::min(static_cast<std::size_t>(n), out.size());
}

bool includes_all(const std::vector<dds_guid_t>& present, const std::vector<dds_guid_t>& required) {
  return std::all_of(required.begin(), required.end(), [&](const dds_guid_t& r) {
    return std::any_of(present.begin(), present.end(), [&](const dds_guid_t& p) { return same(p, r); });
  });
}

}  // namespace tf::dds
