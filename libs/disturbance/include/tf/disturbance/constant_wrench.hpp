#pragma once
// Constant lumped force (NED) and torque (body), e.g. f_a = [5, 3, 0] N of thesis 5.6.3.
#include "tf/disturbance/scenario_ranges.hpp"
#include "tf/disturbance/source.hpp"

namespace tf::disturbance {

struct ConstantWrenchParams {
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
  void validate() const;
};
/// disturbances: {type: constant_wrench, ...} (at least one of the two keys).
inline constexpr params::Field<ConstantWrenchParams> kConstantWrenchFields[] = {
    {"force_ned_N", "N", &ConstantWrenchParams::force_ned_N, ranges::kForceN, "force, NED"},
    {"torque_body_Nm", "N m", &ConstantWrenchParams::torque_body_Nm, ranges::kTorqueNm, "torque, body frame"},
};

class ConstantWrench final : public DisturbanceSource {
 public:
  explicit ConstantWrench(const ConstantWrenchParams& params);
  [[nodiscard]] SourceOutput evaluate(double time_s,
                                      const dynamics::RigidBodyState& state) const override;

 private:
  ConstantWrenchParams params_;
};

}  // namespace tf::disturbance
