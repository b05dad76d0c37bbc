add_executable(trustfly-learner main.cpp vehicle_learner.cpp)
target_link_libraries(trustfly-learner PRIVATE trustfly::service)
trustfly_warnings(trustfly-learner)
install(TARGETS trustfly-learner RUNTIME DESTINATION bin)
