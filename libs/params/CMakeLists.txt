# Header-only checks shared by every parameter struct's validate().
trustfly_library(NAME params DEPS Eigen3::Eigen)
