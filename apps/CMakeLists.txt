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

# cavoid-cdm: main() in cavoid_cdm.cpp; per subcommand its options (cdm/*_options.cpp) and its
# work (cdm/run_*.cpp); shared pieces in cdm/common.cpp, cdm/problem_inputs.cpp, cdm/help.cpp.
add_executable(
  cavoid-cdm
  cavoid_cdm.cpp
  cdm/common.cpp
  cdm/help.cpp
  cdm/problem_inputs.cpp
  cdm/pc_options.cpp
  cdm/run_pc.cpp
  cdm/plan_options.cpp
  cdm/run_plan.cpp
  cdm/plan_one_rows.cpp
  cdm/plan_oem.cpp
  cdm/run_plan_several.cpp
  cdm/several_rows.cpp
  cdm/plan_several_operations.cpp
  cdm/plan_several_execution_error.cpp
  cdm/tradespace_options.cpp
  cdm/run_tradespace.cpp
  cdm/plan_pc_method.cpp
  cdm/plan_pc_method_several.cpp)
target_include_directories(cavoid-cdm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cavoid-cdm PRIVATE cavoid::cavoid cavoid_cli CLI11::CLI11)
cavoid_target_options(cavoid-cdm)
if(CAVOID_INSTALL)
  install(TARGETS cavoid-cdm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
