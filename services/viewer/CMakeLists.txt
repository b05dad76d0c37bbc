# trustfly-viewer: live view over the Foxglove WebSocket protocol, and a browser page.
find_package(nlohmann_json 3.11 REQUIRED)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/web/index.html VIEWER_INDEX_HTML)
if(VIEWER_INDEX_HTML MATCHES "\\)tfweb\"")
  message(FATAL_ERROR "services/viewer/web/index.html must not contain the raw-string delimiter )tfweb\"")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS web/index.html)
configure_file(web_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/web_page.cpp @ONLY)
add_executable(trustfly-viewer main.cpp topic_streams.cpp steering.cpp ${CMAKE_CURRENT_BINARY_DIR}/web_page.cpp)
target_include_directories(trustfly-viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trustfly-viewer PRIVATE trustfly::service trustfly::foxglove_ws trustfly::idl_text
                      nlohmann_json::nlohmann_json)
trustfly_warnings(trustfly-viewer)
install(TARGETS trustfly-viewer RUNTIME DESTINATION bin)
