trustfly_test(NAME math_test
  SOURCES
    so3_hat_vee_test.cpp
    so3_exp_log_test.cpp
    so3_jacobian_test.cpp
    so3_conversions_test.cpp
  DEPS trustfly::math)
