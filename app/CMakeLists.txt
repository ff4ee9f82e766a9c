file(GLOB PROPWAVE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(propwave ${PROPWAVE_APP_SOURCES})
target_link_libraries(propwave PRIVATE propwave_lib CLI11::CLI11 propwave_warnings)
target_compile_definitions(propwave PRIVATE
  PROPWAVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PROPWAVE_DEFAULT_PYTHON="${PROPWAVE_PYTHON}")
install(TARGETS propwave)
install(FILES ${CMAKE_SOURCE_DIR}/tools/figures.py DESTINATION share/propwave)
