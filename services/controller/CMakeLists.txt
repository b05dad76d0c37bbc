add_executable(trustfly-controller main.cpp)
target_link_libraries(trustfly-controller PRIVATE trustfly::service)
trustfly_warnings(trustfly-controller)
install(TARGETS trustfly-controller RUNTIME DESTINATION bin)
