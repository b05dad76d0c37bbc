#pragma once
// The plant's topics: it writes the true and the measured state (with state_source:
// estimated, the sensor samples for trustfly-estimator instead), reads the actuator
// command and the disturbance wrench.
#include <optional>
#include <string>
#include <vector>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/sensor_samples.hpp"
#include "tf/core/wall_clock.hpp"
#include "tf/service/node.hpp"
#include "tf/service/peer_waits.hpp"
#include "tf/sim/roles.hpp"

namespace tf::plant {

struct PlantEndpoints {
  explicit PlantEndpoints(service::Node& node)
      : truth(node.participant(), dds::topic_spec("state_true"), node.step_writer_qos(node.stream_qos())),
        measured(node.participant(), dds::topic_spec("state_measured"), node.step_writer_qos(node.stream_qos())),
        command(node.participant(), dds::topic_spec("actuator_command"), node.stream_qos()),
        wrench(node.participant(), dds::topic_spec("disturbance_wrench"), node.stream_qos()) {
    if (node.spec().state_source == sim::StateSource::kEstimated) {
      samples.emplace(node.participant(), dds::topic_spec("sensor_samples"), node.step_writer_qos(node.stream_qos()));
      // Never read: its matches tell which participant writes the estimate (the stream's
      // QoS, so that it matches; one sample kept).
      auto newest = node.stream_qos();
      newest.history_depth = 1;
      estimate_probe.emplace(node.participant(), dds::topic_spec("state_estimated"), newest);
    }
  }

  /// State plant.step(). The measured state first: its readers (controller, learner)
  /// run on the other core, while the disturbance service, which reads the true state,
  /// shares the plant's core and would otherwise preempt the plant before the
  /// controller's state is out.
  void publish(const sim::PlantRole& plant, service::Node& node) {
    const bridge::Stamp stamp{node.spec().vehicle_id, plant.step(), plant.time_s(), core::wall_time_ns()};
    if (samples) {
      node.write(*samples, bridge::to_message(stamp, *plant.sensor_batch(), imu_storage, aiding_storage));
    } else {
      node.write(measured, bridge::to_message(stamp, plant.measured(), plant.measured_extras()));
    }
    node.write(truth, bridge::to_message(stamp, plant.truth(), plant.truth_extras()));
  }

  // The topics are volatile: state 0 must not go out before the peers listen, i.e. the
  // participant that writes the wrench reads the true state and the one that writes the
  // command reads the measured state. Recorders (`--wait-for-recorders`, e.g. a logger)
  // are no peers of the lockstep and a run outruns the late-joiner history within
  // milliseconds, so the plant can be told to wait for them too.
  void wait_for_peers(const service::Node& node, const std::vector<std::string>& recorders) {
    const auto timeout = node.peer_timeout();
    if (!command.wait_for_writers(1, timeout))
      throw std::runtime_error(
          "no writer of 'trustfly/actuator/command' (the controller) appeared within the peer timeout");
    if (!wrench.wait_for_writers(1, timeout))
      throw std::runtime_error(
          "no writer of 'trustfly/disturbance/wrench' (the disturbance service) appeared within the peer timeout");
    service::wait_for_peer_reader(truth, wrench, timeout, "the disturbance service");
    if (samples) {
      // The estimator's own estimate reaches a late controller (lockstep streams keep
      // their first steps for late joiners); the plant needs the estimator listening.
      if (!estimate_probe->wait_for_writers(1, timeout))
        throw std::runtime_error(
            "no writer of 'trustfly/state/estimated' (trustfly-estimator) appeared within the peer timeout");
      service::wait_for_peer_reader(*samples, *estimate_probe, timeout, "the estimator");
      service::wait_for_recorders(node.participant(), recorders, {&truth, &*samples}, timeout);
    } else {
      service::wait_for_peer_reader(measured, command, timeout, "the controller");
      service::wait_for_recorders(node.participant(), recorders, {&truth, &measured}, timeout);
    }
  }

  dds::Writer<trustfly_VehicleState> truth;
  dds::Writer<trustfly_VehicleState> measured;
  dds::Reader<trustfly_ActuatorCommand> command;
  dds::Reader<trustfly_DisturbanceWrench> wrench;
  std::optional<dds::Writer<trustfly_SensorSamples>> samples;
  std::optional<dds::Reader<trustfly_VehicleState>> estimate_probe;
  std::vector<trustfly_ImuSample> imu_storage;  // a queued write holds them until it is sent
  std::vector<trustfly_AidingSample> aiding_storage;
};

}  // namespace tf::plant
