#pragma once
// trustfly_SensorSamples <-> tf::sensors::SensorBatch (exact copies), the plant's sensor
// output that the trustfly-estimator service fuses.
#include <vector>

#include "tf/bridge/stamp.hpp"
#include "tf/sensors/measurements.hpp"
#include "trustfly.h"

namespace tf::bridge {

/// IDL bounds of SensorSamples (sequence<ImuSample, 100>, sequence<AidingSample, 32>).
inline constexpr std::size_t kMaxImuSamplesPerStep = 100;
inline constexpr std::size_t kMaxAidingSamplesPerStep = 32;

/// The message's sequences point into the storage vectors, which must outlive it.
/// Throws std::invalid_argument naming the field beyond the IDL bounds.
trustfly_SensorSamples to_message(const Stamp& stamp, const sensors::SensorBatch& batch,
                                  std::vector<trustfly_ImuSample>& imu_storage,
                                  std::vector<trustfly_AidingSample>& aiding_storage);
/// Into `out`, reusing its capacity. An unknown aiding kind is copied as its number (the
/// receiver's check, sim::EstimatorRole::batch_problem, refuses it).
void sensor_batch(const trustfly_SensorSamples& m, sensors::SensorBatch& out);

}  // namespace tf::bridge
