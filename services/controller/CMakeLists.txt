add_executable(trustfly-controller main.cpp control_step.cpp learner_session.cpp snapshot_receiver.cpp adopted_writers.cpp learner_adoption.cpp
                                   wire_limits.cpp)
target_link_libraries(trustfly-controller PRIVATE trustfly::service trustfly::recording)
trustfly_warnings(trustfly-controller)
install(TARGETS trustfly-controller RUNTIME DESTINATION bin)
