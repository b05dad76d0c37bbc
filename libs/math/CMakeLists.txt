# SO(3) tools (thesis Ch. 2, eqs. 2.5-2.11). Pure math: Eigen only.
trustfly_library(NAME math
  SOURCES
    src/so3_hat_vee.cpp
    src/so3_exp_log.cpp
    src/so3_jacobians.cpp
    src/so3_projection.cpp
    src/so3_euler_quaternion.cpp
  DEPS Eigen3::Eigen)
