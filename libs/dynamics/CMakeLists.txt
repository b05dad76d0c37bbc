# trustfly::dynamics: the 6-DoF quadrotor plant (thesis 2.1, 2.4), its integrator,
# rotor/motor/drag/contact models, scheduled mass properties and the sensor model.
trustfly_library(NAME dynamics
  SOURCES
    src/vehicle_params.cpp
    src/presets.cpp
    src/mixer.cpp
    src/motor_lag.cpp
    src/mass_schedule.cpp
    src/ground_contact.cpp
    src/plant.cpp
    src/sensors.cpp
  DEPS trustfly::math trustfly::params Eigen3::Eigen)
