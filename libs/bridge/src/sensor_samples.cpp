#include "tf/bridge/sensor_samples.hpp"

#include <stdexcept>
#include <string>

namespace tf::bridge {
namespace {

void put(const Eigen::Vector3d& v, double (&out)[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v[i];
}
Eigen::Vector3d get(const double (&in)[3]) { return {in[0], in[1], in[2]}; }

template <class Sequence, class Element>
void point_at(Sequence& sequence, std::vector<Element>& storage) {
  sequence._length = sequence._maximum = static_cast<std::uint32_t>(storage.size());
  sequence._buffer = storage.empty() ? nullptr : storage.data();
  sequence._release = false;
}

}  // namespace

trustfly_SensorSamples to_message(const Stamp& stamp, const sensors::SensorBatch& batch,
                                  std::vector<trustfly_ImuSample>& imu_storage,
                                  std::vector<trustfly_AidingSample>& aiding_storage) {
  if (batch.imu.size() > kMaxImuSamplesPerStep) {
    throw std::invalid_argument("SensorSamples.imu: " + std::to_string(batch.imu.size()) +
                                " IMU samples in one control period, at most 100 travel (control_period_s x "
                                "the IMU rate)");
  }
  if (batch.aiding.size() > kMaxAidingSamplesPerStep) {
    throw std::invalid_argument("SensorSamples.aiding: " + std::to_string(batch.aiding.size()) +
                                " aiding measurements in one control period, at most 32 travel");
  }
  trustfly_SensorSamples m{};
  write_stamp(stamp, m);
  imu_storage.resize(batch.imu.size());
  for (std::size_t i = 0; i < batch.imu.size(); ++i) {
    auto& out = imu_storage[i];
    out = trustfly_ImuSample{};
    out.tick = batch.imu[i].tick;
    put(batch.imu[i].angular_velocity_body_radps, out.angular_velocity_body_radps);
    put(batch.imu[i].specific_force_body_mps2, out.specific_force_body_mps2);
  }
  aiding_storage.resize(batch.aiding.size());
  for (std::size_t i = 0; i < batch.aiding.size(); ++i) {
    const auto& z = batch.aiding[i].measurement;
    auto& out = aiding_storage[i];
    out = trustfly_AidingSample{};
    out.kind = static_cast<trustfly_AidingKind>(static_cast<int>(z.kind));
    out.sample_tick = z.sample_tick;
    out.delivery_tick = batch.aiding[i].delivery_tick;
    put(z.value, out.value);
    put(z.noise_std, out.noise_std);
  }
  point_at(m.imu, imu_storage);
  point_at(m.aiding, aiding_storage);
  for (std::size_t i = 0; i < 4; ++i) m.rotor_speed_radps[i] = batch.rotor_speed_radps[i];
  m.on_ground = batch.on_ground;
  return m;
}

void sensor_batch(const trustfly_SensorSamples& m, sensors::SensorBatch& out) {
  out.clear();
  for (std::uint32_t i = 0; i < m.imu._length; ++i) {
    const auto& in = m.imu._buffer[i];
    out.imu.push_back({in.tick, get(in.angular_velocity_body_radps), get(in.specific_force_body_mps2)});
  }
  for (std::uint32_t i = 0; i < m.aiding._length; ++i) {
    const auto& in = m.aiding._buffer[i];
    sensors::DeliveredAiding a;
    a.delivery_tick = in.delivery_tick;
    a.measurement.kind = static_cast<sensors::AidingKind>(static_cast<int>(in.kind));
    a.measurement.sample_tick = in.sample_tick;
    a.measurement.value = get(in.value);
    a.measurement.noise_std = get(in.noise_std);
    out.aiding.push_back(a);
  }
  for (std::size_t i = 0; i < 4; ++i) out.rotor_speed_radps[i] = m.rotor_speed_radps[i];
  out.on_ground = m.on_ground;
}

}  // namespace tf::bridge
