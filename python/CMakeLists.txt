# The Python extension cavoid._cavoid and the pure-Python package around it.
#
# Two ways in: `pip install .` (scikit-build-core sets SKBUILD and installs the module into
# the wheel's cavoid/ folder), or a plain CMake build with -DCAVOID_BUILD_PYTHON=ON, which
# lays the package out in <build>/python/cavoid and registers the pytest suite with ctest.
find_package(Python 3.8 REQUIRED COMPONENTS Interpreter Development.Module)
# pybind11 before 2.12 reads NumPy 2's array descriptors wrongly (a crash on the first
# Eigen argument): prefer the pybind11 installed for this interpreter (pip's build
# requirement, or `pip install pybind11`), then the system's (Debian's is 2.10, fine with
# Debian's NumPy 1.24).
if(NOT pybind11_DIR)
  execute_process(COMMAND ${Python_EXECUTABLE} -m pybind11 --cmakedir
    OUTPUT_VARIABLE pybind11_cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE no_pip_pybind11 ERROR_QUIET)
  if(no_pip_pybind11 EQUAL 0)
    set(pybind11_DIR ${pybind11_cmake_dir})
  endif()
endif()
find_package(pybind11 2.10 CONFIG REQUIRED)
if(pybind11_VERSION VERSION_LESS 2.12)
  message(WARNING "pybind11 ${pybind11_VERSION} does not support NumPy 2: use NumPy < 2 with this build, "
                  "or pip install 'pybind11>=2.12' for ${Python_EXECUTABLE}")
endif()

pybind11_add_module(_cavoid MODULE
  src/module.cpp
  src/bind_core.cpp
  src/bind_impulsive.cpp
  src/bind_electrostatic.cpp
  src/bind_cdm.cpp
  src/bind_shielded.cpp
  src/bind_pc.cpp
  src/bind_pc_methods.cpp
  src/bind_nc.cpp
  src/bind_restitution.cpp
  src/bind_multi.cpp
  src/bind_dynamics.cpp
  src/bind_batch.cpp
  src/bind_operations.cpp
  src/bind_execution_error.cpp
  src/bind_pc_method_plans.cpp)
target_link_libraries(_cavoid PRIVATE cavoid::cavoid)
cavoid_target_options(_cavoid)

set(CAVOID_PY_FILES __init__.py __init__.pyi _cavoid.pyi constants.pyi wang_schaub.pyi py.typed
    avoidance.py conjunction.py electrostatic.py impulsive.py batch.py)

if(SKBUILD)
  install(TARGETS _cavoid LIBRARY DESTINATION cavoid)
  return()
endif()

# Build-tree package: <build>/python/cavoid holds the module and copies of the .py files.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/cavoid)
set_target_properties(_cavoid PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
foreach(f IN LISTS CAVOID_PY_FILES)
  configure_file(cavoid/${f} ${package_dir}/${f} COPYONLY)
endforeach()

if(CAVOID_BUILD_TESTS)
  # The suite needs numpy and pytest in the interpreter CMake found (pass
  # -DPython_EXECUTABLE=<venv>/bin/python to choose it); without them the test is skipped
  # (exit 77), not failed: scripts/run-python-tests.sh makes such a venv.
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import numpy, pytest"
    RESULT_VARIABLE have_pytest OUTPUT_QUIET ERROR_QUIET)
  if(have_pytest EQUAL 0)
    add_test(NAME python.pytest
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  else()
    add_test(NAME python.pytest COMMAND ${CMAKE_COMMAND} -E echo
      "python.pytest skipped: ${Python_EXECUTABLE} lacks numpy or pytest (see scripts/run-python-tests.sh)")
    set(skip_cmd TRUE)
  endif()
  set(test_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}")
  if(TARGET cavoid-sweep)  # the CSV cross-check against the C++ CLI
    list(APPEND test_env "CAVOID_SWEEP_EXE=$<TARGET_FILE:cavoid-sweep>")
  endif()
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${test_env}")
  if(skip_cmd)
    set_tests_properties(python.pytest PROPERTIES SKIP_REGULAR_EXPRESSION "python.pytest skipped")
  endif()
endif()
