#pragma once
// The three vehicles of the thesis as C++ values, identical to configs/vehicles/*.yaml
// (the YAML files are what services load; these exist so tests and benchmarks need no
// files). Sources and the choices made where the thesis is silent are in the YAML
// comments and configs/vehicles/README.md.
#include "tf/dynamics/vehicle_params.hpp"

namespace tf::dynamics::presets {

/// Thesis Table 3.1 (AirSim quad): configs/vehicles/airsim-quad.yaml.
VehicleParams airsim_quad();
/// Thesis Ch. 4 (Parrot Mambo in the MathWorks Simulink model): configs/vehicles/parrot-mini.yaml.
VehicleParams parrot_mini();
/// Thesis Ch. 5 (MATLAB simulation, scenario A/B): configs/vehicles/thesis-ch5.yaml.
VehicleParams thesis_ch5();

}  // namespace tf::dynamics::presets
