add_executable(trustfly-estimator main.cpp)
target_link_libraries(trustfly-estimator PRIVATE trustfly::service)
trustfly_warnings(trustfly-estimator)
install(TARGETS trustfly-estimator RUNTIME DESTINATION bin)
