#pragma once
// The one table of every trustfly topic: name, type, QoS, publisher and rate.
// Services build their QoS from it (qos.hpp); `trustfly topics` prints it; docs/topics.md
// explains it. Change a row here and every participant follows.
#include <chrono>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace tf::dds {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };
/// How readers order samples of one instance from several writers.
enum class DestinationOrder { kBySourceTimestamp, kByReceptionTimestamp };

struct TopicSpec {
  std::string_view id;         ///< short handle used in code and configs, e.g. "state_measured"
  std::string_view name;       ///< DDS topic name, e.g. "trustfly/state/measured"
  std::string_view type_name;  ///< scoped IDL type, e.g. "trustfly::VehicleState"
  Reliability reliability;
  Durability durability;
  std::int32_t history_depth;  ///< keep-last depth; 0 means keep-all
  /// Deadline for real-time runs (offered by the writer, requested by the reader); zero
  /// means none. Lockstep runs drop it: there the plant waits for its peers instead.
  std::chrono::nanoseconds deadline;
  /// Automatic liveliness lease; zero means infinite.
  std::chrono::nanoseconds liveliness_lease;
  std::string_view publisher;    ///< who writes it
  std::string_view rate;         ///< when it is written
  std::string_view description;  ///< what it carries
  /// By source timestamp on our own streams. Topics that programs on other DDS vendors
  /// write use the DDS default, by reception: a reader asking for source order never
  /// matches a writer that cannot offer it (eProsima Fast DDS 2.9 cannot).
  DestinationOrder destination_order;
  /// Who may write and who may read it under access control (docs/security.md): roles
  /// separated by spaces, from security_roles(). `trustfly security init` turns these
  /// into each identity's signed permissions document.
  std::string_view writer_roles;
  std::string_view reader_roles;
};

/// The roles an identity can have: one per service executable (plant, disturbance,
/// controller, learner, logger), the launcher, replay and viewer tools, operators
/// (setpoints and ground-effect choices) and `tools` (read-only: status, topics).
std::span<const std::string_view> security_roles();

/// Every topic, in a stable order.
std::span<const TopicSpec> topic_table();

/// The row with this id; throws std::out_of_range listing the known ids.
const TopicSpec& topic_spec(std::string_view id);

/// The row with this DDS topic name, or nullptr.
const TopicSpec* find_topic_by_name(std::string_view name);

/// The table as aligned text (one row per topic), as `trustfly topics` prints it.
std::string format_topic_table();

}  // namespace tf::dds
