# Fails when the C++ example in README.md differs from the one the install test compiles
# (tests/consumer/readme_example.cpp, between its "README example" markers), ignoring
# leading blanks. Usage: cmake -DREADME=... -DEXAMPLE=... -P check_readme_example.cmake
file(READ ${README} readme)
file(READ ${EXAMPLE} example)
string(REGEX MATCH "```cpp\n#include <cavoid/cavoid.hpp>\n\n([^`]*)```" _ "${readme}")
set(from_readme "${CMAKE_MATCH_1}")
string(REGEX MATCH "// README example begins\n(.*)  // README example ends" _ "${example}")
set(from_example "${CMAKE_MATCH_1}")
foreach(var from_readme from_example)
  string(REGEX REPLACE "\n[ ]+" "\n" ${var} "\n${${var}}")
  string(STRIP "${${var}}" ${var})
endforeach()
if(from_readme STREQUAL "" OR NOT from_readme STREQUAL from_example)
  message(FATAL_ERROR "README.md's example and ${EXAMPLE} differ:\n--- README\n${from_readme}\n--- example\n${from_example}")
endif()
message(STATUS "README example and ${EXAMPLE} agree")
