add_executable(trustfly-plant main.cpp realtime.cpp)
target_link_libraries(trustfly-plant PRIVATE trustfly::service)
trustfly_warnings(trustfly-plant)
install(TARGETS trustfly-plant RUNTIME DESTINATION bin)
