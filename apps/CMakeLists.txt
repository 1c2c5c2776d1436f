find_package(CLI11 2.1 CONFIG REQUIRED)

add_executable(cavoid-sweep cavoid_sweep.cpp)
target_link_libraries(cavoid-sweep PRIVATE cavoid::cavoid cavoid_cli CLI11::CLI11)
cavoid_target_options(cavoid-sweep)

add_executable(cavoid-charge cavoid_charge.cpp)
target_link_libraries(cavoid-charge PRIVATE cavoid::cavoid cavoid_cli CLI11::CLI11)
cavoid_target_options(cavoid-charge)

if(CAVOID_INSTALL)
  install(TARGETS cavoid-sweep cavoid-charge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

add_executable(cavoid-cdm cavoid_cdm.cpp)
target_link_libraries(cavoid-cdm PRIVATE cavoid::cavoid cavoid_cli CLI11::CLI11)
cavoid_target_options(cavoid-cdm)
if(CAVOID_INSTALL)
  install(TARGETS cavoid-cdm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
