// trajectory: a list of pieces. Each piece starts when the previous one ends, or at
// `start_s` (absolute sim time), and may blend in over `blend_s` seconds (C^4). Pieces
// are sampled in their own local time. Types and keys: docs/scenarios.md.
#include <cmath>

#include "tf/scenario/loaders.hpp"
#include "tf/trajectory/flip.hpp"
#include "tf/trajectory/hover.hpp"
#include "tf/trajectory/minimum_snap.hpp"
#include "tf/trajectory/point_to_point.hpp"
#include "tf/trajectory/sequence.hpp"
#include "tf/trajectory/sinusoidal.hpp"

namespace tf::scenario {
namespace {

using trajectory::kOpenEnded;

Eigen::Vector3d vec3(const config::Node& node, std::string_view key) {
  const auto v = node.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

double duration_or_open(const config::Node& piece) {
  return piece.has("duration_s") ? piece.number("duration_s", 1e-3, 1e6) : kOpenEnded;
}

trajectory::SinusoidalAxis load_axis(const config::Node& piece, std::string_view key) {
  trajectory::SinusoidalAxis a;
  if (const auto n = piece.optional_child(key)) {
    n->expect_keys({"offset", "rate", "amplitude", "angular_frequency_radps", "phase_rad"});
    a.offset = n->number_or("offset", 0, -1e6, 1e6);
    a.rate = n->number_or("rate", 0, -1e3, 1e3);
    a.amplitude = n->number_or("amplitude", 0, -1e4, 1e4);
    a.angular_frequency_radps = n->number_or("angular_frequency_radps", 0, -1e3, 1e3);
    a.phase_rad = n->number_or("phase_rad", 0, -1e3, 1e3);
  }
  return a;
}

std::shared_ptr<const trajectory::Trajectory> load_piece(const config::Node& piece, const std::string& type) {
  using namespace trajectory;
  if (type == "hover") {
    piece.expect_keys({"type", "start_s", "blend_s", "position_ned_m", "yaw_rad", "duration_s"});
    return std::make_shared<HoverTrajectory>(vec3(piece, "position_ned_m"), piece.number_or("yaw_rad", 0, -10, 10),
                                             duration_or_open(piece));
  }
  if (type == "takeoff" || type == "landing") {
    piece.expect_keys({"type", "start_s", "blend_s", "from_ned_m", "altitude_m", "duration_s", "yaw_rad"});
    const double yaw = piece.number_or("yaw_rad", 0, -10, 10);
    const double duration = piece.number("duration_s", 1e-2, 1e4);
    if (type == "takeoff")
      return std::make_shared<PointToPointTrajectory>(
          make_takeoff(vec3(piece, "from_ned_m"), piece.number("altitude_m", 0.01, 1e4), duration, yaw));
    return std::make_shared<PointToPointTrajectory>(make_landing(vec3(piece, "from_ned_m"), duration, yaw));
  }
  if (type == "point_to_point") {
    piece.expect_keys({"type", "start_s", "blend_s", "from_ned_m", "to_ned_m", "from_yaw_rad", "to_yaw_rad", "duration_s"});
    PointToPointParams p;
    p.start_ned_m = vec3(piece, "from_ned_m");
    p.end_ned_m = vec3(piece, "to_ned_m");
    p.start_yaw_rad = piece.number_or("from_yaw_rad", 0, -10, 10);
    p.end_yaw_rad = piece.number_or("to_yaw_rad", 0, -10, 10);
    p.duration_s = piece.number("duration_s", 1e-2, 1e4);
    return validated_at(piece, [&] { return std::make_shared<PointToPointTrajectory>(p); });
  }
  if (type == "figure8_ch4" || type == "figure8_ch5" || type == "helix_ch4") {
    piece.expect_keys({"type", "start_s", "blend_s", "duration_s"});
    const double d = duration_or_open(piece);
    if (type == "figure8_ch4") return std::make_shared<SinusoidalTrajectory>(make_thesis_ch4_figure_eight(d));
    if (type == "figure8_ch5") return std::make_shared<SinusoidalTrajectory>(make_thesis_ch5_figure_eight(d));
    return std::make_shared<SinusoidalTrajectory>(make_thesis_elliptical_helix(d));
  }
  if (type == "sinusoid") {
    piece.expect_keys({"type", "start_s", "blend_s", "duration_s", "north", "east", "down", "yaw"});
    SinusoidalParams p;
    p.position_ned_m = {load_axis(piece, "north"), load_axis(piece, "east"), load_axis(piece, "down")};
    p.yaw_rad = load_axis(piece, "yaw");
    p.duration_s = duration_or_open(piece);
    return validated_at(piece, [&] { return std::make_shared<SinusoidalTrajectory>(p); });
  }
  if (type == "flip") {
    piece.expect_keys({"type", "start_s", "blend_s", "axis_body", "rotation_rate_radps", "turns", "yaw_rad",
                       "position_ned_m", "thrust_N"});
    FlipParams p;
    if (piece.has("axis_body")) p.axis_body = vec3(piece, "axis_body");
    p.rotation_rate_radps = piece.number_or("rotation_rate_radps", p.rotation_rate_radps, -1e3, 1e3);
    p.turns = piece.number_or("turns", 1, 1e-3, 100);
    p.yaw_rad = piece.number_or("yaw_rad", 0, -10, 10);
    if (piece.has("position_ned_m")) p.position_ned_m = vec3(piece, "position_ned_m");
    if (piece.has("thrust_N")) p.thrust_N = piece.number("thrust_N", 0, 1e5);
    return validated_at(piece, [&] { return std::make_shared<FlipTrajectory>(p); });
  }
  if (type == "minimum_snap") {
    piece.expect_keys({"type", "start_s", "blend_s", "waypoints", "segment_durations_s", "nominal_speed_mps",
                       "nominal_yaw_rate_radps", "min_segment_duration_s"});
    MinimumSnapParams p;
    for (const auto& w : piece.child("waypoints").elements()) {
      w.expect_keys({"position_ned_m", "yaw_rad"});
      p.waypoints.push_back({vec3(w, "position_ned_m"), w.number_or("yaw_rad", 0, -10, 10)});
    }
    if (piece.has("segment_durations_s")) p.segment_durations_s = piece.numbers("segment_durations_s");
    p.nominal_speed_mps = piece.number_or("nominal_speed_mps", p.nominal_speed_mps, 1e-3, 100);
    p.nominal_yaw_rate_radps = piece.number_or("nominal_yaw_rate_radps", p.nominal_yaw_rate_radps, 1e-3, 100);
    p.min_segment_duration_s = piece.number_or("min_segment_duration_s", p.min_segment_duration_s, 1e-2, 1e4);
    return validated_at(piece, [&] { return std::make_shared<MinimumSnapTrajectory>(p); });
  }
  piece.child("type").fail(
      "expected one of hover, takeoff, landing, point_to_point, figure8_ch4, figure8_ch5, helix_ch4, sinusoid, "
      "flip, minimum_snap, got '" + type + "'");
}

}  // namespace

std::shared_ptr<const trajectory::Trajectory> load_trajectory(const config::Node& list) {
  const auto pieces = list.elements();
  if (pieces.empty()) list.fail("expected at least one trajectory piece");
  trajectory::SequenceBuilder builder;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const auto& piece = pieces[i];
    const std::string type = piece.get<std::string>("type");
    auto traj = load_piece(piece, type);
    const double blend_s = piece.number_or("blend_s", 0, 0, 1e4);
    if (i + 1 < pieces.size() && !std::isfinite(traj->duration_s()) && !pieces[i + 1].has("start_s")) {
      piece.fail("an open-ended piece (no duration_s) must be last, or the next piece needs start_s");
    }
    validated_at(piece, [&] {
      if (piece.has("start_s")) {
        builder.at(piece.number("start_s", 0, 1e6), traj, blend_s);
      } else {
        builder.then(traj, blend_s);
      }
    });
  }
  return validated_at(list, [&] { return std::make_shared<trajectory::TrajectorySequence>(builder.build()); });
}

}  // namespace tf::scenario
