add_executable(trustfly-disturbance main.cpp)
target_link_libraries(trustfly-disturbance PRIVATE trustfly::service)
trustfly_warnings(trustfly-disturbance)
install(TARGETS trustfly-disturbance RUNTIME DESTINATION bin)
